//! No English words on a Japanese screen but names and acronyms: every text of every screen
//! in Japanese, at both sizes, is read word by word against an allow-list of names (people,
//! methods, types, units, file formats) and the joint names of the built-in skeletons, which
//! come from the CMU files. Words in `code` (a command to type) are code, not English. The
//! title (the talk's title in both languages, by design) and the references (the works' own
//! titles) are left out.

use super::shown;
use kaiten::text::Lang;

/// Screens whose English is the point: the talk's English title, the works cited.
const BILINGUAL_SCREENS: [&str; 2] = ["title", "references"];

/// Names a Japanese screen writes in Latin letters: kaiten itself, representations and
/// methods named by their letters (expmap, slerp, nlerp, exp, log, cos), types (float, Mat4,
/// Vec3, Quat, SoA), people (Karcher, Markley, Delaunay, Lee, Shin, Alexa), units, file
/// formats, the Ctrl key, BVH's "End Site" and what the developer's status line names (fps,
/// bits, the renderer and its backend).
const NAMES: [&str; 40] = [
    "kaiten", "expmap", "slerp", "nlerp", "exp", "log", "cos", "dt", "float", "Mat4", "Vec3",
    "Quat", "SoA", "Karcher", "Markley", "Delaunay", "Lee", "Shin", "Alexa", "cm", "mm", "kg",
    "ms", "rad", "Hz", "ppm", "bvh", "amc", "asf", "obj", "Ctrl", "End", "Site", "fps", "bits",
    "llvmpipe", "vulkan", "gl", "metal", "dx12",
];

/// The words of `text` in Latin letters (two letters or more, digits allowed after the
/// first), less what lies between backticks.
pub fn latin_words(text: &str) -> Vec<String> {
    let prose: String = text
        .split('`')
        .enumerate()
        .filter(|(i, _)| i % 2 == 0)
        .map(|(_, s)| s)
        .collect::<Vec<_>>()
        .join(" ");
    let mut out = Vec::new();
    let mut word = String::new();
    for c in prose.chars().chain([' ']) {
        if c.is_ascii_alphabetic() || (!word.is_empty() && c.is_ascii_digit()) {
            word.push(c);
        } else {
            if word.chars().count() >= 2 {
                out.push(std::mem::take(&mut word));
            }
            word.clear();
        }
    }
    out
}

/// Whether `word` may stand on a Japanese screen: an acronym (capitals and digits: FK, IK,
/// PCA, CMU, ACL, RK4, XYZ), a symbol (a letter and digits: q0, v1), a name of [`NAMES`] or a
/// joint's name in `joints`.
fn allowed(word: &str, joints: &[String]) -> bool {
    word.chars()
        .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit())
        || word.chars().skip(1).all(|c| c.is_ascii_digit())
        || NAMES.contains(&word)
        || joints.iter().any(|j| j == word)
}

#[test]
fn latin_words_are_read_and_code_is_left_out() {
    assert_eq!(
        latin_words("和 vs q0·q1、RK4 と Mat4 (`kaiten bench fk FILE`)"),
        ["vs", "q0", "q1", "RK4", "Mat4"]
    );
    assert!(!allowed("vs", &[]) && allowed("q0", &[]));
    assert!(allowed("PCA", &[]) && allowed("LeftUpLeg", &["LeftUpLeg".into()]));
}

#[test]
fn a_japanese_screen_shows_no_english_words_but_names() {
    use kaiten::mocap::procedural::{dance, jump, walk};
    let joints: Vec<String> = [dance(), walk(1.4, 20.0), jump()]
        .iter()
        .flat_map(|m| m.skeleton.joints.iter().map(|j| j.name.clone()))
        .collect();
    let mut problems = Vec::new();
    let mut words = 0;
    for shown in shown().iter().filter(|s| s.lang == Lang::Ja) {
        for layout in &shown.layouts {
            if BILINGUAL_SCREENS.contains(&layout.demo.as_str()) {
                continue;
            }
            for text in &layout.texts {
                for word in latin_words(&text.text) {
                    words += 1;
                    if !allowed(&word, &joints) {
                        problems.push(format!(
                            "{}: {word:?} in {:?}",
                            layout.demo,
                            text.text.replace('\n', "")
                        ));
                    }
                }
            }
        }
    }
    // The check has something to check: names and acronyms are all over the talk.
    assert!(words > 100, "only {words} Latin words");
    problems.sort();
    problems.dedup();
    assert!(
        problems.is_empty(),
        "{} English words on Japanese screens:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// A claim on an English screen is named by its sentence, as on a Japanese one, never by the
/// CLI's id (`composition-order`).
#[test]
fn an_english_screen_names_no_claim_by_its_id() {
    let mut problems = Vec::new();
    for shown in shown().iter().filter(|s| s.lang == Lang::En) {
        for layout in &shown.layouts {
            for text in &layout.texts {
                for id in kaiten::claims::ids::ALL {
                    if text
                        .text
                        .split(|c: char| c.is_whitespace() || c == '(' || c == ')' || c == ':')
                        .any(|w| w == id)
                    {
                        problems.push(format!(
                            "{} at {}: {id} in {:?}",
                            layout.demo, shown.name, text.text
                        ));
                    }
                }
            }
        }
    }
    problems.sort();
    problems.dedup();
    assert!(
        problems.is_empty(),
        "claim ids on English screens:\n{}",
        problems.join("\n")
    );
}
