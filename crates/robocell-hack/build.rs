// A build script makes cargo count the crate's [build-dependencies] (the proc-macro side
// of the unified features, see src/lib.rs).
fn main() {}
