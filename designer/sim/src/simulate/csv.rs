//! `trajectory.csv`: one row per output time, header
//! `t,x1,…,xN,u1,u2,H_l,V` (`H_l = ½|x_ℓ|²`, `V = Hs²/2 + x3²/2`, eq. (v)).
//! Numbers are printed in Rust's shortest round-trip form.

use super::integrate::Trajectory;
use super::summary::{lyapunov, partial_energy};

/// The header line (without newline) for order `n`.
pub fn header(n: usize) -> String {
    let mut cols = vec!["t".to_string()];
    cols.extend((1..=n).map(|i| format!("x{i}")));
    cols.extend(["u1", "u2", "H_l", "V"].map(String::from));
    cols.join(",")
}

/// The whole file.
pub fn render(run: &Trajectory, beta: f64) -> String {
    let mut out = Vec::new();
    write(run, beta, &mut out).expect("writing to memory does not fail");
    String::from_utf8(out).expect("the CSV is ASCII")
}

/// The whole file, row by row into `w` (so a long run is never held in
/// memory as text).
pub fn write(run: &Trajectory, beta: f64, w: &mut dyn std::io::Write) -> std::io::Result<()> {
    let n = run.samples.first().map_or(3, |s| s.x.len());
    writeln!(w, "{}", header(n))?;
    for s in &run.samples {
        write!(w, "{}", s.t)?;
        for v in s.x.iter().chain(&s.u).copied().chain([partial_energy(&s.x), lyapunov(&s.x, beta)]) {
            write!(w, ",{v}")?;
        }
        writeln!(w)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::integrate::Sample;
    use super::*;

    #[test]
    fn header_and_rows() {
        assert_eq!(header(4), "t,x1,x2,x3,x4,u1,u2,H_l,V");
        let run = Trajectory {
            samples: vec![Sample { t: 0.5, x: vec![1.0, 2.0, 3.0], u: [-6.0, 0.25] }],
            effort: 0.0,
            steps: 0,
            stop: None,
        };
        assert_eq!(render(&run, 0.5), "t,x1,x2,x3,u1,u2,H_l,V\n0.5,1,2,3,-6,0.25,2.5,6.5\n");
    }
}
