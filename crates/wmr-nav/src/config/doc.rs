//! The default configuration as commented TOML, its comments taken from the JSON Schema (whose
//! descriptions are the fields' doc comments, read at compile time).

use super::Config;
use serde_json::Value;

/// Longest comment line, characters.
const WIDTH: usize = 99;

/// `config` as TOML, every table and key under its documentation.
pub(super) fn annotated(config: &Config, schema: &Value) -> String {
    let text = toml::to_string(config).unwrap_or_default();
    let mut out = String::from(
        "# wmr-nav configuration. Every table and key is optional; a config file sets only\n\
         # what it changes. Units are SI (m, s, rad); planner costs are in cell lengths.\n\
         # `wmr-nav config --schema` prints the JSON Schema of this file.\n",
    );
    let mut table: Option<(Vec<String>, Vec<String>)> = None; // (path, keys seen)
    for line in text.lines() {
        let t = line.trim();
        if let Some(h) = t.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            if let Some((path, seen)) = table.take() {
                out.push_str(&unset_keys(schema, &path, &seen));
            }
            let path: Vec<String> = h.split('.').map(str::to_string).collect();
            out.push('\n');
            if let Some(d) = property(schema, &path).and_then(description) {
                out.push_str(&comment(&first_sentence(&d)));
            }
            table = Some((path, Vec::new()));
        } else if let (Some((path, seen)), Some((key, _))) = (table.as_mut(), t.split_once(" = ")) {
            let key = key.trim().to_string();
            let mut p = path.clone();
            p.push(key.clone());
            if let Some(d) = property(schema, &p).and_then(description) {
                out.push_str(&comment(&first_sentence(&d)));
            }
            seen.push(key);
        }
        if !t.is_empty() {
            out.push_str(line);
            out.push('\n');
        }
    }
    if let Some((path, seen)) = table.take() {
        out.push_str(&unset_keys(schema, &path, &seen));
    }
    out
}

/// Comments for the keys of the table at `path` that the defaults leave unset (derived or
/// optional values), with their whole documentation, which says what happens when unset.
fn unset_keys(schema: &Value, path: &[String], seen: &[String]) -> String {
    let Some(def) = property(schema, path).map(|p| resolve(schema, p)) else {
        return String::new();
    };
    let Some(props) = def.get("properties").and_then(Value::as_object) else {
        return String::new();
    };
    let mut out = String::new();
    for (key, p) in props {
        let is_table = resolve(schema, p).get("properties").is_some() && !is_optional(p);
        if seen.contains(key) || is_table {
            continue;
        }
        if let Some(d) = description(p) {
            out.push_str(&comment(&d));
        }
        out.push_str(&format!("# {key} = (not set)\n"));
    }
    out
}

/// True if the schema allows `null` (an `Option` field).
fn is_optional(p: &Value) -> bool {
    let nullable_type = match p.get("type") {
        Some(Value::Array(ts)) => ts.iter().any(|t| t == "null"),
        Some(t) => t == "null",
        None => false,
    };
    let nullable_alt = ["anyOf", "oneOf"].iter().any(|k| {
        p.get(*k)
            .and_then(Value::as_array)
            .is_some_and(|alts| alts.iter().any(|a| a.get("type").is_some_and(|t| t == "null")))
    });
    nullable_type || nullable_alt
}

/// The schema of the property at `path` (table names, then a key), following `$ref`s.
pub(super) fn property<'a>(schema: &'a Value, path: &[String]) -> Option<&'a Value> {
    let mut node = schema;
    for name in path {
        node = resolve(schema, node).get("properties")?.get(name)?;
    }
    Some(node)
}

/// `node`, or the definition its `$ref` (directly or in an `anyOf` with null) points to.
fn resolve<'a>(schema: &'a Value, node: &'a Value) -> &'a Value {
    let reference = node.get("$ref").and_then(Value::as_str).or_else(|| {
        node.get("anyOf")?.as_array()?.iter().find_map(|a| a.get("$ref").and_then(Value::as_str))
    });
    match reference.and_then(|r| r.strip_prefix("#/$defs/")) {
        Some(name) => schema.get("$defs").and_then(|d| d.get(name)).unwrap_or(node),
        None => node,
    }
}

/// The description of a property, or of the definition it refers to.
fn description(p: &Value) -> Option<String> {
    p.get("description")
        .and_then(Value::as_str)
        .map(|s| s.split_whitespace().collect::<Vec<_>>().join(" "))
}

/// Text up to the first full stop that ends a sentence (followed by a space and a capital or a
/// backquote, or the end), without rustdoc link brackets.
pub(super) fn first_sentence(text: &str) -> String {
    let b = text.as_bytes();
    let mut end = text.len();
    for i in 0..b.len() {
        let ends_text = i + 1 == b.len();
        let next_starts_sentence = i + 2 < b.len()
            && b[i + 1] == b' '
            && (b[i + 2].is_ascii_uppercase() || b[i + 2] == b'`');
        if b[i] == b'.' && (ends_text || next_starts_sentence) {
            end = i + 1;
            break;
        }
    }
    text[..end].replace("[`", "`").replace("`]", "`")
}

/// `text` as comment lines of at most [`WIDTH`] characters.
fn comment(text: &str) -> String {
    let mut out = String::new();
    let mut line = String::from("#");
    for word in text.replace("[`", "`").replace("`]", "`").split_whitespace() {
        if line.len() + 1 + word.len() > WIDTH && line.len() > 1 {
            out.push_str(&line);
            out.push('\n');
            line = String::from("#");
        }
        line.push(' ');
        line.push_str(word);
    }
    out.push_str(&line);
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_sentence_stops_at_a_sentence_end() {
        assert_eq!(first_sentence("Speed, m/s. Default 0.3 m/s."), "Speed, m/s.");
        assert_eq!(first_sentence("Gain 0.5 of e.g. x. More"), "Gain 0.5 of e.g. x.");
        assert_eq!(first_sentence("No end"), "No end");
        assert_eq!(first_sentence("See [`Foo`]. Then"), "See `Foo`.");
    }

    /// Every key printed has a comment above it, and the text parses back to the defaults.
    #[test]
    fn every_key_is_documented_and_the_text_parses_back() {
        let text = Config::annotated_defaults();
        let mut prev = "";
        let mut keys = 0;
        for line in text.lines() {
            if line.contains(" = ") && !line.starts_with('#') && !line.starts_with('[') {
                keys += 1;
                assert!(prev.starts_with("# "), "no comment above `{line}`");
            }
            prev = line;
        }
        assert!(keys > 60, "{keys} keys");
        assert!(text.contains("# a1, gain on the longitudinal error e1, 1/s."), "{text}");
        assert_eq!(Config::from_toml_str(&text).unwrap(), Config::default());
    }

    /// Every property of every table in the schema has a description (so a new field without a
    /// doc comment fails here), and derived values are listed although unset.
    #[test]
    fn every_schema_property_is_described() {
        let schema = Config::schema();
        let defs = schema["$defs"].as_object().unwrap();
        for (name, def) in defs {
            for (key, p) in def.get("properties").and_then(Value::as_object).into_iter().flatten() {
                assert!(description(p).is_some(), "{name}.{key} has no description");
            }
        }
        let text = Config::annotated_defaults();
        for unset in ["band_lethal_radius_m = (not set)", "known_points = (not set)"] {
            assert!(text.contains(unset), "`{unset}` missing");
        }
    }
}
