//! The criterion benchmarks of the robocell kernels live in `benches/` (one file per
//! capability; `make bench`, docs/performance.md). This crate has no code of its own: it
//! exists so that criterion is a dependency of the benchmarks only, never of `cargo test`.
