//! Format 1: every malformed fixture fails with its own rule; files round-trip; lids are found.

mod common;

use pullsense::world::{World, WorldErrorKind};

/// Each fixture in `tests/fixtures/bad` against the rule named in `EXPECTED.txt`.
#[test]
fn every_malformed_fixture_names_its_rule() {
    let dir = common::root().join("tests/fixtures/bad");
    let expected = std::fs::read_to_string(dir.join("EXPECTED.txt")).unwrap();
    let mut rules = std::collections::BTreeSet::new();
    let mut count = 0;
    for line in expected
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let (file, rule) = line.split_once(' ').unwrap();
        let path = dir.join(file);
        let bytes = std::fs::read(&path).unwrap();
        let err = World::from_toml_bytes(&bytes, file).expect_err(file);
        let msg = err.to_string();
        assert!(msg.starts_with(file), "{msg}");
        assert!(
            msg.contains(&format!("[rule: {rule}]")),
            "{file}: expected rule {rule}, got: {msg}"
        );
        assert!(!msg.contains('\n'), "{msg}");
        rules.insert(rule.to_string());
        count += 1;
    }
    assert!(count >= 15, "only {count} fixtures");
    assert!(rules.len() >= 15, "only {} distinct rules", rules.len());
}

#[test]
fn unknown_key_is_named() {
    let e = World::from_toml_str("format = 1\nname = \"x\"\nsurfce = []\n", "t.toml").unwrap_err();
    assert_eq!(
        e.kind,
        WorldErrorKind::UnknownKey {
            key: "surfce".into()
        }
    );
}

#[test]
fn world_round_trips_through_its_file() {
    for path in common::world_files() {
        let w = common::load(&path);
        let text = w.to_file().to_toml_string();
        let again = World::from_toml_str(&text, "again").unwrap();
        assert_eq!(w.surface(), again.surface(), "{}", path.display());
        assert_eq!(w.lids(), again.lids());
    }
}

#[test]
fn lids_keep_a_level_shoulder_out() {
    // A flat shoulder level with the lid: the lid runs only over the pit.
    let w = common::world_of(&[
        [-0.3, 0.0],
        [-0.2, 0.0],
        [-0.1, 0.0],
        [0.0, -0.1],
        [0.1, 0.0],
        [0.3, -0.02],
    ]);
    assert_eq!(w.lids().len(), 1);
    assert_eq!((w.lids()[0].a, w.lids()[0].b), (2, 4));
    // Two pits on one level line give two lids.
    let w = common::world_of(&[
        [-0.3, 0.0],
        [-0.2, 0.0],
        [-0.15, -0.05],
        [-0.1, 0.0],
        [0.1, 0.0],
        [0.15, -0.05],
        [0.2, 0.0],
        [0.3, 0.0],
    ]);
    let lids: Vec<(usize, usize)> = w.lids().iter().map(|l| (l.a, l.b)).collect();
    assert_eq!(lids, vec![(1, 3), (4, 6)]);
}

#[test]
fn given_unknown_pairs_are_used() {
    let text = "format = 1\nname = \"v\"\nsurface = [[-0.3, -0.03], [-0.1, 0.0], [0.0, -0.08], [0.1, 0.0], [0.3, -0.03]]\nunknown = [[1, 3]]\n";
    let w = World::from_toml_str(text, "v").unwrap();
    assert_eq!((w.lids()[0].a, w.lids()[0].b), (1, 3));
    assert!(w.in_free_area(pullsense::geometry::v2(0.0, 0.05)));
    assert!(!w.in_free_area(pullsense::geometry::v2(0.0, -0.01)));
}
