//! JSON objects with a repeated key are malformed: `serde_json` keeps the
//! last occurrence, so a certificate could show a reader one `expr` and the
//! checker another. One pass over the text, before anything is parsed,
//! refuses them.

use std::collections::HashSet;
use std::fmt;

use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

/// Any JSON value whose objects, at every depth, have distinct keys.
pub struct Unique;

impl<'de> Deserialize<'de> for Unique {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Unique, D::Error> {
        d.deserialize_any(UniqueVisitor)
    }
}

struct UniqueVisitor;

impl<'de> Visitor<'de> for UniqueVisitor {
    type Value = Unique;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Unique, A::Error> {
        let mut keys = HashSet::new();
        while let Some(key) = map.next_key::<String>()? {
            if !keys.insert(key.clone()) {
                return Err(serde::de::Error::custom(format!("the key {key:?} is repeated in one object")));
            }
            map.next_value::<Unique>()?;
        }
        Ok(Unique)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Unique, A::Error> {
        while seq.next_element::<Unique>()?.is_some() {}
        Ok(Unique)
    }

    fn visit_bool<E>(self, _: bool) -> Result<Unique, E> {
        Ok(Unique)
    }
    fn visit_i64<E>(self, _: i64) -> Result<Unique, E> {
        Ok(Unique)
    }
    fn visit_u64<E>(self, _: u64) -> Result<Unique, E> {
        Ok(Unique)
    }
    fn visit_f64<E>(self, _: f64) -> Result<Unique, E> {
        Ok(Unique)
    }
    fn visit_str<E>(self, _: &str) -> Result<Unique, E> {
        Ok(Unique)
    }
    fn visit_unit<E>(self) -> Result<Unique, E> {
        Ok(Unique)
    }
}

/// `Ok` when every object of `text` has distinct keys.
pub fn distinct_keys(text: &str) -> Result<(), String> {
    serde_json::from_str::<Unique>(text).map(|_| ()).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::distinct_keys;

    #[test]
    fn a_repeated_key_is_refused_at_any_depth() {
        assert!(distinct_keys(r#"{"a": 1, "b": [{"c": 2, "d": {"e": null}}]}"#).is_ok());
        let top = distinct_keys(r#"{"a": 1, "a": 2}"#).unwrap_err();
        assert!(top.contains("\"a\" is repeated"), "{top}");
        let deep = distinct_keys(r#"{"s": [{"x": {"terms": [], "terms": []}}]}"#).unwrap_err();
        assert!(deep.contains("\"terms\" is repeated"), "{deep}");
        assert!(distinct_keys(r#"[{"a": 1}, {"a": 2}]"#).is_ok(), "the same key in two objects is fine");
    }
}
