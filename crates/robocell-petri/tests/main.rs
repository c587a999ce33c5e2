//! The integration tests of robocell-petri (Petri-net analyses, the readers and the explorer), one test binary for the
//! whole folder: each file is a module, so the tests are compiled and linked once
//! instead of once per file. Run one module with `cargo test -p robocell-petri --test integration <module>::`.

mod analyses;
mod bounded_analyses;
mod classic;
mod explorer;
mod fuzz_net_files;
mod pnml;
mod pnml_hostile;
mod random_nets;
mod textbook;
