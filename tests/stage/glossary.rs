//! One term per concept: no string of any table uses a variant the glossary
//! ([`kaiten::text::glossary::GLOSSARY`]) forbids.

use kaiten::text::glossary::GLOSSARY;

/// Every (area.name, English, Japanese) of the catalogue.
fn strings() -> Vec<(String, &'static str, &'static str)> {
    kaiten::catalogue::all()
        .into_iter()
        .flat_map(|(area, table)| {
            table
                .into_iter()
                .map(move |(name, tr)| (format!("{area}.{name}"), tr.en, tr.ja))
        })
        .collect()
}

/// The forbidden variants found in `strings`, one line each.
fn variants(strings: &[(String, &str, &str)]) -> Vec<String> {
    let mut out = Vec::new();
    for (at, en, ja) in strings {
        for term in GLOSSARY {
            for bad in term.not_en.iter().filter(|b| en.contains(**b)) {
                out.push(format!(
                    "{at}: {bad:?} in {en:?}; the glossary says {:?}",
                    term.en
                ));
            }
            for bad in term.not_ja.iter().filter(|b| ja.contains(**b)) {
                out.push(format!(
                    "{at}: {bad:?} in {ja:?}; the glossary says {:?}",
                    term.ja
                ));
            }
        }
    }
    out
}

#[test]
fn no_string_uses_a_variant_the_glossary_forbids() {
    let all = strings();
    assert!(all.len() > 300, "the catalogue has {} strings", all.len());
    let found = variants(&all);
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn a_forbidden_variant_is_found() {
    let planted = [(
        "test.planted".to_string(),
        "the half-angle log",
        "クォータニオン (四元数)",
    )];
    assert_eq!(variants(&planted).len(), 2);
}
