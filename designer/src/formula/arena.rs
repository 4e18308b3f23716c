//! Building node arenas: smart constructors that fold constants (and the
//! neutral elements 0 and 1) as they go, and the compaction that drops the
//! nodes folding left unreachable.

use num_traits::{One, Pow, Zero};

use super::{BigRational, Formula, Id, Node};

/// A growing arena. Every constructor returns the id of a node whose children
/// are already in the arena, so the arena stays in post-order.
#[derive(Debug, Default)]
pub(super) struct Builder {
    pub(super) nodes: Vec<Node>,
}

impl Builder {
    /// An arena that starts with `nodes` (already in post-order).
    pub(super) fn from_nodes(nodes: Vec<Node>) -> Builder {
        Builder { nodes }
    }

    fn push(&mut self, node: Node) -> Id {
        self.nodes.push(node);
        self.nodes.len() - 1
    }

    /// The constant at `id`, if that node is a number.
    pub(super) fn number_at(&self, id: Id) -> Option<&BigRational> {
        match &self.nodes[id] {
            Node::Number(c) => Some(c),
            _ => None,
        }
    }

    pub(super) fn is_zero(&self, id: Id) -> bool {
        self.number_at(id).is_some_and(Zero::is_zero)
    }

    fn is_one(&self, id: Id) -> bool {
        self.number_at(id).is_some_and(One::is_one)
    }

    /// The constant `c`.
    pub(super) fn number(&mut self, c: BigRational) -> Id {
        self.push(Node::Number(c))
    }

    /// Variable `index`.
    pub(super) fn var(&mut self, index: usize) -> Id {
        self.push(Node::Var(index))
    }

    /// `a + b`, folded when either is 0 or both are constants.
    pub(super) fn add(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.number_at(a), self.number_at(b)) {
            let c = x + y;
            return self.number(c);
        }
        if self.is_zero(b) {
            return a;
        }
        if self.is_zero(a) {
            return b;
        }
        self.push(Node::Add(a, b))
    }

    /// `a − b`, folded when `b` is 0, `a` is 0 (to `−b`) or both are constants.
    pub(super) fn sub(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.number_at(a), self.number_at(b)) {
            let c = x - y;
            return self.number(c);
        }
        if self.is_zero(b) {
            return a;
        }
        if self.is_zero(a) {
            return self.neg(b);
        }
        self.push(Node::Sub(a, b))
    }

    /// `a · b`, folded when either is 0 or 1 or both are constants.
    pub(super) fn mul(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.number_at(a), self.number_at(b)) {
            let c = x * y;
            return self.number(c);
        }
        if self.is_zero(a) {
            return a;
        }
        if self.is_zero(b) {
            return b;
        }
        if self.is_one(a) {
            return b;
        }
        if self.is_one(b) {
            return a;
        }
        self.push(Node::Mul(a, b))
    }

    /// `−a`, folded for a constant and for a double negation.
    pub(super) fn neg(&mut self, a: Id) -> Id {
        match &self.nodes[a] {
            Node::Number(c) => {
                let c = -c;
                self.number(c)
            }
            Node::Neg(inner) => *inner,
            _ => self.push(Node::Neg(a)),
        }
    }

    /// `a^k`, folded for `k ≤ 1` and for a constant base (computed exactly:
    /// the caller bounds the size first when it must).
    pub(super) fn pow(&mut self, a: Id, k: u32) -> Id {
        if k == 0 {
            return self.number(BigRational::one());
        }
        if k == 1 {
            return a;
        }
        if let Some(c) = self.number_at(a) {
            let c = Pow::pow(c, k);
            return self.number(c);
        }
        self.push(Node::Pow(a, k))
    }

    /// The formula rooted at `root`, keeping only the nodes it reaches.
    pub(super) fn finish(self, root: Id) -> Formula {
        Formula { nodes: compact(self.nodes, root) }
    }
}

/// The nodes reachable from `root`, renumbered in the same (post-)order, with
/// `root` last.
fn compact(mut nodes: Vec<Node>, root: Id) -> Vec<Node> {
    nodes.truncate(root + 1);
    let mut reachable = vec![false; nodes.len()];
    reachable[root] = true;
    for i in (0..nodes.len()).rev() {
        if reachable[i] {
            for child in nodes[i].children() {
                reachable[child] = true;
            }
        }
    }
    if reachable.iter().all(|&r| r) {
        return nodes;
    }
    let mut new_index = vec![usize::MAX; nodes.len()];
    let mut out = Vec::with_capacity(reachable.iter().filter(|&&r| r).count());
    for (i, node) in nodes.into_iter().enumerate() {
        if reachable[i] {
            new_index[i] = out.len();
            out.push(node.renumbered(&new_index));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn int(v: i64) -> BigRational {
        BigRational::from_integer(v.into())
    }

    #[test]
    fn constants_and_neutral_elements_fold() {
        let mut b = Builder::default();
        let x = b.var(0);
        let two = b.number(int(2));
        let three = b.number(int(3));
        let six = b.mul(two, three);
        assert_eq!(b.number_at(six), Some(&int(6)));
        let zero = b.number(int(0));
        assert_eq!(b.add(x, zero), x);
        assert_eq!(b.add(zero, x), x);
        assert_eq!(b.mul(x, zero), zero);
        let one = b.number(int(1));
        assert_eq!(b.mul(one, x), x);
        let minus_x = b.neg(x);
        assert_eq!(b.neg(minus_x), x);
        assert_eq!(b.pow(x, 1), x);
        let eight = b.pow(two, 3);
        assert_eq!(b.number_at(eight), Some(&int(8)));
        let minus = b.sub(zero, x);
        assert_eq!(b.nodes[minus], Node::Neg(x));
    }

    #[test]
    fn finishing_drops_unreachable_nodes() {
        let mut b = Builder::default();
        let two = b.number(int(2));
        let three = b.number(int(3));
        let x = b.var(1);
        let six = b.mul(two, three);
        let root = b.mul(six, x);
        let f = b.finish(root);
        assert_eq!(f.nodes, vec![Node::Var(1), Node::Number(int(6)), Node::Mul(1, 0)]);
    }
}
