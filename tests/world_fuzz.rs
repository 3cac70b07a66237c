//! No input makes world loading panic: arbitrary bytes, arbitrary TOML, arbitrary polylines.

use proptest::prelude::*;
use pullsense::world::{World, WorldFile};

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, .. ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let _ = World::from_toml_bytes(&bytes, "fuzz");
    }

    #[test]
    fn arbitrary_toml_values_never_panic(
        format in any::<i64>(),
        name in ".{0,8}",
        eps in proptest::num::f64::ANY,
        pts in proptest::collection::vec(proptest::collection::vec(proptest::num::f64::ANY, 0..4), 0..8),
        pairs in proptest::collection::vec(proptest::collection::vec(-3i64..12, 0..4), 0..3),
    ) {
        let file = WorldFile { format, name, description: None, eps: Some(eps), surface: pts, unknown: Some(pairs) };
        let _ = World::from_file(&file);
        let _ = World::from_toml_str(&file.to_toml_string(), "fuzz");
    }

    #[test]
    fn valid_random_polylines_keep_the_invariants(
        ys in proptest::collection::vec(-0.2f64..0.05, 3..12),
        dx in proptest::collection::vec(0.003f64..0.08, 12),
    ) {
        let mut x = -0.3;
        let mut surface = Vec::new();
        for (i, &y) in ys.iter().enumerate() {
            surface.push(vec![x, y]);
            x += dx[i];
        }
        let file = WorldFile { format: 1, name: "p".into(), description: None, eps: None, surface, unknown: None };
        if let Ok(w) = World::from_file(&file) {
            for lid in w.lids() {
                prop_assert!(lid.b >= lid.a + 2);
                let (a, b) = w.lid_points(*lid);
                let d = b - a;
                for p in &w.surface().points()[lid.a + 1..lid.b] {
                    prop_assert!(pullsense::geometry::cross(d, p - a) < 0.0);
                }
            }
        }
    }
}
