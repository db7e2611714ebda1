//! Reading TOML text: the one place that turns a `toml` parse error into a message a person can
//! act on (where, and what), used by every configuration reader of the crate.

use std::path::Path;

/// Collapses whitespace runs (newlines included) to single spaces: every message of the crate
/// is one line.
pub fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Where and what a TOML parse error is: `(location, message)`. The location is
/// `file:line:column`, `line:column` or the file alone, whichever is known; the message is the
/// parser's on one line, followed by the offending line quoted (`toml` does not always name the
/// key) when that line is short enough to read.
pub fn describe_error(
    e: &toml::de::Error,
    text: &str,
    origin: Option<&Path>,
) -> (Option<String>, String) {
    let start = e.span().map(|span| span.start.min(text.len()));
    let line_col = start.map(|start| {
        let upto = &text[..start];
        let line = upto.matches('\n').count() + 1;
        let col = upto.len() - upto.rfind('\n').map_or(0, |i| i + 1) + 1;
        format!("{line}:{col}")
    });
    let location = match (origin, line_col) {
        (Some(p), Some(lc)) => Some(format!("{}:{lc}", p.display())),
        (Some(p), None) => Some(p.display().to_string()),
        (None, lc) => lc,
    };
    let quoted = start
        .and_then(|start| {
            let from = text[..start].rfind('\n').map_or(0, |i| i + 1);
            let to = text[start..].find('\n').map_or(text.len(), |i| start + i);
            let line = text[from..to].trim();
            (!line.is_empty() && line.len() <= 80).then(|| format!(" (in `{line}`)"))
        })
        .unwrap_or_default();
    (location, format!("{}{quoted}", one_line(e.message())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_file_line_column_and_quote_the_line() {
        let text = "[a]\nx = 1\nbad = = 2\n";
        let e = toml::from_str::<toml::Table>(text).unwrap_err();
        let (loc, msg) = describe_error(&e, text, Some(Path::new("f.toml")));
        let loc = loc.unwrap();
        assert!(loc.starts_with("f.toml:3:"), "{loc}");
        assert!(msg.contains("(in `bad = = 2`)"), "{msg}");
        assert!(!msg.contains('\n'));
        let (loc, _) = describe_error(&e, text, None);
        assert!(loc.unwrap().starts_with("3:"));
    }

    #[test]
    fn one_line_joins_lines() {
        assert_eq!(one_line(" a\n  b\tc \n"), "a b c");
    }
}
