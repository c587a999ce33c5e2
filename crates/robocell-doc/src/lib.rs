//! Located documents: every robocell file format (robots, platforms, nets, motion
//! plans, cells) is YAML or JSON read through this crate, so every error names the
//! file, the line and column, the field path and what would be valid.
//!
//! A document is parsed once into a [`serde_json::Value`] tree plus a map from each
//! field path (`joints[1].theta`) to the line and column where it starts. Typed
//! descriptions are then deserialized from the tree with `serde_path_to_error`, and
//! semantic checks done afterwards (limits with min > max, …) report through
//! [`Document::error_at`], which looks the path up in the same map.
//!
//! YAML 1.2 is used for both formats: JSON is a subset of it, so one parser gives
//! positions for both.

mod error;
mod limits;
mod message;
mod tree;

pub use error::DocError;
pub use limits::{
    check_no_nul, check_xml_depth, read_text, text_from_bytes, Limits, DEFAULT_LIMITS,
};
pub use message::{clip, clip_quoted, humanize, MAX_ECHO};
pub use tree::{Document, Located};
