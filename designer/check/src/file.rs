//! File bindings: a certificate names files (the emitted code, say) by
//! path and SHA-256, so that the statements it proves are tied to exactly
//! those bytes.
//!
//! A path is relative to the certificate's directory; absolute paths are
//! refused as malformed, so a certificate means the same wherever its
//! directory is copied. The hash is 64 lowercase hex digits. A missing file
//! or another hash is a failure of the certificate (exit 1).

use std::path::Path;

use sha2::{Digest, Sha256};

use crate::Failure;
use crate::schema::FileHash;

/// The SHA-256 of `bytes`, as lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// Checks one binding against the file under `base_dir`.
pub fn check(base_dir: &Path, f: &FileHash) -> Result<(), Failure> {
    let lower_hex = |c: char| c.is_ascii_digit() || ('a'..='f').contains(&c);
    if f.sha256.len() != 64 || !f.sha256.chars().all(lower_hex) {
        return Err(Failure::Malformed(format!("sha256 {:?} is not 64 lowercase hex digits", f.sha256)));
    }
    if f.path.is_empty() || Path::new(&f.path).is_absolute() {
        return Err(Failure::Malformed("the path must be relative and nonempty".to_string()));
    }
    let bytes = std::fs::read(base_dir.join(&f.path)).map_err(|e| Failure::Fails(format!("cannot be read: {e}")))?;
    if sha256_hex(&bytes) != f.sha256 {
        return Err(Failure::Fails("sha256 mismatch".to_string()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_known_strings() {
        assert_eq!(sha256_hex(b""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
        assert_eq!(sha256_hex(b"abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    }
}
