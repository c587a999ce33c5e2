//! `inertia_check`: a link inertia that breaks the triangle inequality of principal moments
//! loads with a located note (`warn`, the default) or is refused (`strict`); a negative
//! principal moment is always refused.

use robocell_core::model::InertiaCheck;
use robocell_core::Robot;
use robocell_doc::Document;

fn file(check: &str, inertia: &str) -> String {
    format!(
        "name: one\n{check}joints:\n  - {{theta: q, s: 0, a: 0.3, alpha: 0,\n     link: {{mass: 1, inertia: {inertia}}}}}\n"
    )
}

#[test]
fn warn_is_the_default_and_notes_the_row() {
    let robot = Robot::parse(&file("", "[0.01, 0.02, 0.05, 0, 0, 0]"), "one.yaml").unwrap();
    assert_eq!(robot.notes.len(), 1);
    let note = &robot.notes[0];
    assert!(note.starts_with("one.yaml:4:"), "{note}");
    assert!(note.contains("at `joints[0].link.inertia`"), "{note}");
    assert!(
        note.contains("I1 + I2 = 3.000000e-2 < I3 = 5.000000e-2"),
        "{note}"
    );
    // the model keeps the numbers as given
    assert!((robot.joints[0].inertial.inertia[(2, 2)] - 0.05).abs() < 1e-15);
}

#[test]
fn strict_refuses_and_an_override_wins() {
    let text = file("inertia_check: strict\n", "[0.01, 0.02, 0.05, 0, 0, 0]");
    let err = Robot::parse(&text, "one.yaml").unwrap_err().to_string();
    assert!(err.contains("`inertia_check: strict` refuses it"), "{err}");
    let doc = Document::parse(&text, "one.yaml").unwrap();
    let robot = Robot::from_document_checked(&doc, Some(InertiaCheck::Warn)).unwrap();
    assert_eq!(robot.notes.len(), 1);
    let relaxed = Document::parse(&file("", "[0.01, 0.02, 0.05, 0, 0, 0]"), "one.yaml").unwrap();
    assert!(Robot::from_document_checked(&relaxed, Some(InertiaCheck::Strict)).is_err());
}

#[test]
fn a_rigid_body_has_no_note_and_a_negative_moment_is_an_error() {
    let ok = Robot::parse(&file("", "[0.01, 0.02, 0.03, 0, 0, 0]"), "one.yaml").unwrap();
    assert!(ok.notes.is_empty());
    let err = Robot::parse(&file("", "[0.01, -0.02, 0.03, 0, 0, 0]"), "one.yaml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("negative principal moment"), "{err}");
}
