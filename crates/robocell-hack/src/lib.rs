//! robocell's workspace-hack crate, generated and kept by `cargo hakari`: it depends on the
//! third-party crates that the workspace's builds reach with different feature sets (the
//! Python extension through PyO3 and rust-numpy, the tests through their dev-dependencies)
//! with the union of those features, and every workspace crate depends on it. So
//! `maturin develop` and `cargo test` resolve every shared dependency to the same features
//! and the workspace is compiled once for both. No code: only the dependency list matters.
//! After changing dependencies: `cargo hakari generate && cargo hakari manage-deps`
//! (`cargo install cargo-hakari`); tests/test_build_features.py says when it is stale.
