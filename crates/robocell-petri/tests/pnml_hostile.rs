//! Hostile PNML (docs/limits.md): deep nesting, DTDs and entity tricks, huge node
//! counts are refused in one located line; never a crash.

use robocell_petri::pnml;

fn nested_pages(depth: usize) -> String {
    format!(
        "<pnml><net id=\"n\">{}<place id=\"p\"/><transition id=\"t\"/>\
         <arc id=\"a\" source=\"p\" target=\"t\"/>{}</net></pnml>",
        "<page id=\"x\">".repeat(depth),
        "</page>".repeat(depth)
    )
}

#[test]
fn deep_pages_are_refused_not_a_crash() {
    let e = pnml::parse(&nested_pages(100_000), "deep.pnml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("nested more than 128 levels"), "{e}");
    assert!(e.starts_with("deep.pnml:1:"), "{e}");
    let ok = pnml::parse(&nested_pages(100), "ok.pnml");
    assert!(ok.is_ok(), "{ok:?}");
}

#[test]
fn dtd_and_entities_are_refused() {
    let bomb = "<?xml version=\"1.0\"?><!DOCTYPE pnml [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;\">]>\
                <pnml><net id=\"n\"><page id=\"p\"><place id=\"&b;\"/></page></net></pnml>";
    let e = pnml::parse(bomb, "bomb.pnml").unwrap_err().to_string();
    assert!(e.contains("bomb.pnml:1:"), "{e}");
    assert!(e.contains("a DOCTYPE is not allowed"), "{e}");
    let xxe =
        "<!DOCTYPE pnml [<!ENTITY x SYSTEM \"file:///etc/passwd\">]><pnml><net id=\"n\"/></pnml>";
    assert!(pnml::parse(xxe, "xxe.pnml").is_err());
}

#[test]
fn huge_and_odd_counts_are_named() {
    let net = |m: &str| {
        format!(
            "<pnml><net id=\"n\"><page id=\"g\"><place id=\"p\"><initialMarking><text>{m}</text>\
             </initialMarking></place></page></net></pnml>"
        )
    };
    let e = pnml::parse(&net(&"9".repeat(5000)), "big.pnml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("too large"), "{e}");
    assert!(e.len() < 300, "bounded echo: {e}");
    let e = pnml::parse(&net("Default,18446744073709551615,red,5"), "sum.pnml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("adds up to more than"), "{e}");
    let e = pnml::parse(&net("a\0b"), "nul.pnml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("NUL byte"), "{e}");
}

#[test]
fn generated_and_dense_sizes_are_checked_before_allocating() {
    use robocell_petri::classic;
    let e = classic::k_machine_cell(1_000_000_000, 1.0, 5.0, 1.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("would need 3000000000 places; the limit is size 100000"),
        "{e}"
    );
    assert!(classic::dining_philosophers(usize::MAX).is_err());
    let net = classic::mutex(5000).unwrap();
    let e = robocell_petri::invariants::p_invariants(&net)
        .unwrap_err()
        .to_string();
    assert!(e.contains("dense 10000 × 10001 matrix"), "{e}");
    assert!(robocell_petri::invariants::p_invariants(&classic::mutex(3).unwrap()).is_ok());
}
