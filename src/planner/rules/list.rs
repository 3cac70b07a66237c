//! The rule list as Markdown (`docs/rules.md`), from the registry.

use super::{Group, REMOVED, Switch, rules};
use std::fmt::Write;

/// The rule list as Markdown (`docs/rules.md`).
pub fn markdown() -> String {
    let mut s = String::new();
    let intro = wrap(
        "Every rule of the planner beyond the paper's loop, from the registry in \
         `src/planner/rules/` (`pullsense rules --markdown` prints this file; a test fails \
         when it is out of date). A pass family left out of `planner.passes` or a fallback left \
         out of `planner.fallbacks` is switched off, an ablation (`pullsense ablate`, which has \
         a variant for every switchable rule of the planner's own); an unknown name is a configuration error. The run \
         record's `found_by` counts, per name, the areas each family entered and each fallback \
         rescued. A rule that is always on says why it cannot be off. The paper's own parts are \
         in [algorithm.md](algorithm.md).",
        "",
    );
    let _ = writeln!(s, "# The planner's rules\n\n{intro}");
    let all = rules();
    for (i, g) in Group::ALL.iter().enumerate() {
        let _ = writeln!(s, "\n## {}. {}\n", i + 1, g.title());
        if !g.intro().is_empty() {
            let _ = writeln!(s, "{}\n", wrap(g.intro(), ""));
        }
        for r in all.iter().filter(|r| r.group == *g) {
            let head = if r.title == r.name {
                format!("`{}`", r.name)
            } else {
                format!("{} (`{}`)", r.title, r.name)
            };
            let _ = writeln!(s, "### {head}\n");
            let _ = writeln!(s, "{}", wrap(&format!("- **What**: {}", r.what), "  "));
            let _ = writeln!(s, "{}", wrap(&format!("- **Why**: {}", r.why), "  "));
            let _ = writeln!(s, "{}", wrap(&format!("- **Where**: {}", r.location), "  "));
            let switch = match r.switch {
                Switch::Pass(p) => format!(
                    "`planner.passes` entry `{}`; measured: row `{}` of the ablation table in \
                     [results](results.md#ablation).",
                    p.name(),
                    p.name()
                ),
                Switch::Fallback(f) => format!(
                    "`planner.fallbacks` entry `{}`; measured: row `{}` of the ablation table in \
                     [results](results.md#ablation).",
                    f.name(),
                    f.name()
                ),
                Switch::Setting(setting) => {
                    format!("`{}` (a rig setting: no ablation row).", setting.text())
                }
                Switch::Core(reason) => format!("none, part of the core: {reason}"),
                Switch::Rig => "none: a rule of the rig's primitives, part of what the \
                                primitive means (see physics.md)."
                    .to_string(),
            };
            let _ = writeln!(s, "{}\n", wrap(&format!("- **Switch**: {switch}"), "  "));
        }
    }
    let _ = writeln!(
        s,
        "\n## {}. Removed rules\n\n{}\n",
        Group::ALL.len() + 1,
        wrap(
            "Rules the planner had and no longer has. A configuration that still names one (or \
             sets one of its parameters) is an error that says so; a results file that does is \
             read without it.",
            ""
        )
    );
    for r in REMOVED {
        let _ = writeln!(s, "### `{}`\n", r.name);
        let _ = writeln!(
            s,
            "{}",
            wrap(&format!("- **What it did**: {}", r.what), "  ")
        );
        let _ = writeln!(
            s,
            "{}\n",
            wrap(&format!("- **Why it went**: {}", r.why), "  ")
        );
    }
    s.truncate(s.trim_end().len());
    s.push('\n');
    s
}

/// `text` wrapped at 100 columns, later lines indented by `indent`.
pub(super) fn wrap(text: &str, indent: &str) -> String {
    let mut out = String::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.len() + 1 + word.len() > 100 {
            out.push_str(&line);
            out.push('\n');
            line = format!("{indent}{word}");
        } else {
            if !line.is_empty() && line != indent {
                line.push(' ');
            }
            line.push_str(word);
        }
    }
    out.push_str(&line);
    out
}
