//! No code of its own: this crate is its dependency list (Cargo.toml), which gives every package of
//! the workspace the same features of each shared dependency (docs/testing.md).
