//! `random:N[:family][@seed]` world specs: N generated worlds, seeds `seed .. seed + N`.

use crate::world::{Family, World, generate};

/// A spec for generated worlds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RandomSpec {
    /// How many worlds.
    pub count: u64,
    /// Their family.
    pub family: Family,
    /// The first seed.
    pub seed: u64,
}

impl RandomSpec {
    /// Parse `random:N[:family][@seed]`; `None` if `text` is not a `random:` spec at all.
    pub fn parse(text: &str) -> Option<Result<RandomSpec, String>> {
        let rest = text.strip_prefix("random:")?;
        Some(Self::parse_body(rest).map_err(|e| format!("world spec `{text}`: {e}")))
    }

    fn parse_body(rest: &str) -> Result<RandomSpec, String> {
        let (body, seed) = match rest.split_once('@') {
            Some((b, s)) => (
                b,
                s.parse::<u64>()
                    .map_err(|_| format!("seed `{s}` is not a whole number >= 0"))?,
            ),
            None => (rest, 0),
        };
        let (n, family) = match body.split_once(':') {
            Some((n, f)) => (n, f.parse::<Family>()?),
            None => (body, Family::Mixed),
        };
        let count = n
            .parse::<u64>()
            .ok()
            .filter(|&c| c >= 1)
            .ok_or_else(|| format!("count `{n}` is not a whole number >= 1"))?;
        if seed.checked_add(count).is_none() {
            return Err("seed + count overflows".to_string());
        }
        Ok(RandomSpec {
            count,
            family,
            seed,
        })
    }
}

/// The worlds of a random spec, in seed order.
pub fn random_worlds(spec: RandomSpec) -> Vec<World> {
    (spec.seed..spec.seed + spec.count)
        .map(|s| {
            World::from_file(&generate(s, spec.family))
                .expect("generated worlds always validate (tests/generator.rs)")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse() {
        let p = |t: &str| RandomSpec::parse(t).unwrap();
        assert_eq!(
            p("random:5").unwrap(),
            RandomSpec {
                count: 5,
                family: Family::Mixed,
                seed: 0
            }
        );
        assert_eq!(
            p("random:3:pits@7").unwrap(),
            RandomSpec {
                count: 3,
                family: Family::Pits,
                seed: 7
            }
        );
        assert_eq!(p("random:2@9").unwrap().seed, 9);
        assert!(RandomSpec::parse("worlds/a.toml").is_none());
        for bad in ["random:0", "random:x", "random:3:cubes", "random:3@-1"] {
            let e = p(bad).unwrap_err();
            assert!(e.contains(bad), "{e}");
        }
    }

    #[test]
    fn worlds_are_named_by_seed() {
        let w = random_worlds(RandomSpec {
            count: 2,
            family: Family::Pits,
            seed: 4,
        });
        assert_eq!(w.len(), 2);
        assert!(w[0].name().contains("4") && w[1].name().contains("5"));
    }
}
