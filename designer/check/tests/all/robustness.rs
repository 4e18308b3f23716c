//! No input makes the checker panic: random damage to the order-3
//! certificate, at the JSON-value level and at the byte level, always ends
//! in a verdict.

use super::common;

use std::panic::{AssertUnwindSafe, catch_unwind};

use designer_check::{check, parse};
use serde_json::{Value, json};

struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n as u64) as usize
    }
}

/// Every JSON pointer into `v`.
fn pointers(v: &Value, here: String, out: &mut Vec<String>) {
    match v {
        Value::Array(items) => {
            for (i, x) in items.iter().enumerate() {
                pointers(x, format!("{here}/{i}"), out);
            }
        }
        Value::Object(map) => {
            for (k, x) in map {
                pointers(x, format!("{here}/{k}"), out);
            }
        }
        _ => {}
    }
    out.push(here);
}

fn verdict(text: &str) -> Result<(), String> {
    let dir = common::fixtures();
    catch_unwind(AssertUnwindSafe(|| {
        let _ = parse(text).and_then(|c| check(&c, &dir));
    }))
    .map_err(|_| text.chars().take(300).collect())
}

#[test]
fn damaged_values_never_panic() {
    let good = common::order3();
    let mut all = Vec::new();
    pointers(&good, String::new(), &mut all);
    let odd = [
        json!(null),
        json!(0),
        json!(-1),
        json!(100_000),
        json!(4_294_967_296u64),
        json!(1.5),
        json!(""),
        json!("x"),
        json!("1/0"),
        json!("-0"),
        json!("99999999999999999999/3"),
        json!([]),
        json!({}),
        json!([0]),
        json!({ "terms": [] }),
        json!({ "ref": "H" }),
        json!({ "const": "0" }),
        json!(["1", [0]]),
        json!(10_001),
        json!("z1"),
        json!("pow"),
        json!({ "pow": [{ "var": "z1" }, 64] }),
    ];
    let mut rng = Lcg(17);
    for _ in 0..600 {
        let mut v = good.clone();
        for _ in 0..1 + rng.below(2) {
            let p = &all[rng.below(all.len())];
            if let Some(slot) = v.pointer_mut(p) {
                *slot = odd[rng.below(odd.len())].clone();
            }
        }
        verdict(&v.to_string()).unwrap_or_else(|t| panic!("panicked on {t}"));
    }
}

#[test]
fn damaged_bytes_never_panic() {
    let good = common::order3_text().into_bytes();
    let mut rng = Lcg(5);
    let alphabet = b"0123456789-/[]{}\":, aze";
    for _ in 0..400 {
        let mut bytes = good.clone();
        for _ in 0..1 + rng.below(3) {
            let i = rng.below(bytes.len());
            bytes[i] = alphabet[rng.below(alphabet.len())];
        }
        let text = String::from_utf8_lossy(&bytes).into_owned();
        verdict(&text).unwrap_or_else(|t| panic!("panicked on {t}"));
    }
}
