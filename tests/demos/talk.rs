//! The talk never contradicts its measurements: every title card's verdicts are the claims
//! engine's on the clip the demo opens with, every claim that does not hold on the built-in
//! dance is told on stage, a conditional claim's card says its condition in both languages, the
//! figures a card quotes are the claims row's, and `kaiten talk --json` says the same as
//! `kaiten claims --builtin CLIP`.

use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::claims::measured::Measured;
use kaiten::claims::{self, ClaimRow, Options, Verdict};
use kaiten::demos::talk::{self, Card};
use kaiten::demos::{Kind, REGISTRY};
use kaiten::mocap::procedural::Builtin;
use kaiten::text::Lang;
use std::collections::HashMap;
use std::process::Command;
use std::sync::OnceLock;

/// The untimed options `kaiten claims --no-timing` uses.
const OPTIONS: Options = Options {
    cm_per_unit: CM_PER_CMU_UNIT,
    timings: false,
};

/// The talk's claims, measured once for every test of this crate (untimed: deterministic).
fn measured() -> &'static Measured {
    static M: OnceLock<Measured> = OnceLock::new();
    M.get_or_init(|| talk::measure(REGISTRY, false))
}

/// The engine's rows on `clip`, checked here directly rather than through the talk's data.
fn engine(clip: Builtin) -> &'static [ClaimRow] {
    static ROWS: OnceLock<HashMap<&'static str, Vec<ClaimRow>>> = OnceLock::new();
    let rows = ROWS.get_or_init(|| {
        talk::clips(REGISTRY)
            .into_iter()
            .map(|c| (c.id(), claims::check(&c.motion(), &OPTIONS)))
            .collect()
    });
    &rows[clip.id()]
}

fn row(clip: Builtin, id: &str) -> &'static ClaimRow {
    engine(clip)
        .iter()
        .find(|r| r.id == id)
        .unwrap_or_else(|| panic!("the claims engine has no row {id:?} on {}", clip.id()))
}

#[test]
fn every_claim_an_entry_names_is_a_claim_of_the_engine() {
    for entry in REGISTRY.iter() {
        for id in entry.claims {
            assert!(
                claims::ids::ALL.contains(id),
                "{}: {id:?} is not a claim id",
                entry.id
            );
            row(entry.clip, id);
        }
    }
    let ids: Vec<&str> = claims::check(&Builtin::Dance.motion(), &OPTIONS)
        .iter()
        .map(|r| r.id)
        .collect();
    assert_eq!(
        ids,
        claims::ids::ALL.to_vec(),
        "the engine's rows, in order"
    );
}

#[test]
fn every_demo_card_shows_the_engines_verdicts_on_its_opening_clip() {
    let mut demos = 0;
    for entry in REGISTRY.iter() {
        let card = Card::of(entry, measured());
        match entry.kind {
            Kind::Screen => assert!(card.is_none(), "{}: a screen has no card", entry.id),
            Kind::Demo { claim } => {
                let card = card.unwrap_or_else(|| panic!("{}: no card", entry.id));
                demos += 1;
                assert_eq!(
                    card.text, claim,
                    "{}: the card is the talk's sentence",
                    entry.id
                );
                assert_eq!(card.clip, entry.clip);
                let ids: Vec<&str> = card.claims.iter().map(|c| c.id).collect();
                assert_eq!(ids, entry.claims.to_vec(), "{}", entry.id);
                for shown in &card.claims {
                    let want = row(entry.clip, shown.id);
                    assert_eq!(
                        shown.verdict,
                        Some(want.verdict),
                        "{}: {}",
                        entry.id,
                        shown.id
                    );
                }
            }
        }
    }
    assert!(demos >= 10, "only {demos} demos");
}

#[test]
fn every_claim_that_does_not_hold_on_the_dance_is_told_on_stage() {
    let told: Vec<&str> = REGISTRY
        .iter()
        .filter(|e| e.clip == Builtin::Dance)
        .flat_map(|e| e.claims.iter().copied())
        .collect();
    let not_holding: Vec<&ClaimRow> = engine(Builtin::Dance)
        .iter()
        .filter(|r| r.verdict != Verdict::Holds)
        .collect();
    // The dance is chosen to show the talk's limits: some claims are conditional on it.
    assert!(!not_holding.is_empty(), "every claim holds on the dance");
    for r in not_holding {
        assert!(
            told.contains(&r.id),
            "{} is {} on the dance but no card or conclusion row names it",
            r.id,
            r.verdict.id()
        );
    }
}

#[test]
fn a_claim_that_does_not_simply_hold_has_its_condition_on_the_card_in_both_languages() {
    let mut conditions = 0;
    for entry in REGISTRY.iter() {
        let Some(card) = Card::of(entry, measured()) else {
            continue;
        };
        for shown in &card.claims {
            let want = row(entry.clip, shown.id);
            let (en, ja) = (shown.condition(Lang::En), shown.condition(Lang::Ja));
            if want.verdict == Verdict::Holds {
                assert_eq!((en, ja), (None, None), "{}: {}", entry.id, shown.id);
                continue;
            }
            let (en, ja) = (
                en.unwrap_or_else(|| panic!("{}: {} has no condition", entry.id, shown.id)),
                ja.unwrap_or_else(|| panic!("{}: {} has no Japanese", entry.id, shown.id)),
            );
            assert_eq!(en, want.why.of(Lang::En), "{}: the engine's line", shown.id);
            assert_eq!(ja, want.why.of(Lang::Ja), "{}: the engine's line", shown.id);
            assert_ne!(en, ja, "{}: the same line in both languages", shown.id);
            assert!(
                ja.chars().any(|c| ('\u{3040}'..='\u{30ff}').contains(&c)),
                "{}: the Japanese condition has no kana: {ja}",
                shown.id
            );
            for text in [&en, &ja] {
                assert!(
                    !text.contains('{'),
                    "{}: a placeholder left: {text}",
                    shown.id
                );
            }
            assert!(
                card.condition(Lang::En).is_some_and(|c| c.contains(&en)),
                "{}: the card's condition line",
                entry.id
            );
            conditions += 1;
        }
    }
    assert!(conditions > 0, "no card has a condition to show");
}

#[test]
fn the_figures_a_card_quotes_are_the_claims_rows() {
    for entry in REGISTRY.iter() {
        for shown in talk::shown(entry, measured()) {
            let want = row(entry.clip, shown.id);
            let got: Vec<(&str, f64)> = shown.figures.iter().map(|f| (f.id, f.value)).collect();
            let expected: Vec<(&str, f64)> = want.figures.iter().map(|f| (f.id, f.value)).collect();
            assert_eq!(got, expected, "{}: {}", entry.id, shown.id);
            // The condition line quotes the row's figures as the readouts show them.
            if let Some(condition) = shown.condition(Lang::En) {
                let quoted = want
                    .figures
                    .iter()
                    .filter(|f| {
                        condition.contains(&kaiten::readout::format_number(f.value))
                            || condition.contains(&f.display())
                    })
                    .count();
                assert!(
                    want.figures.is_empty() || quoted > 0,
                    "{}: {} quotes none of {:?}: {condition}",
                    entry.id,
                    shown.id,
                    want.figures.iter().map(|f| f.display()).collect::<Vec<_>>()
                );
            }
        }
    }
}

#[test]
fn the_notes_lead_with_every_verdict_that_does_not_hold_then_the_presenters_own() {
    for entry in REGISTRY.iter() {
        for lang in [Lang::En, Lang::Ja] {
            let notes = talk::notes(entry, measured(), lang);
            assert!(notes.ends_with(entry.notes.of(lang)), "{}", entry.id);
            let warnings = talk::warnings(entry, measured(), lang);
            let mut at = 0;
            for id in entry.claims {
                let want = row(entry.clip, id);
                if want.verdict == Verdict::Holds {
                    continue;
                }
                let why = want.why.of(lang);
                // Named by the claim as the talk states it, in the notes' language, not by id.
                let claim = want.claim.of(lang);
                let line = warnings
                    .iter()
                    .find(|w| w.contains(claim) && w.contains(&why))
                    .unwrap_or_else(|| panic!("{}: no warning for {id} in {lang:?}", entry.id));
                assert!(!line.contains(id), "{line}");
                assert!(line.starts_with(want.verdict.text().of(lang)), "{line}");
                let found = notes.find(line.as_str()).expect("in the notes");
                assert!(found >= at, "{}: warnings in the claims' order", entry.id);
                at = found;
            }
            if !warnings.is_empty() {
                assert!(
                    notes.starts_with(&warnings[0]),
                    "{}: the notes lead",
                    entry.id
                );
            }
        }
    }
}

/// Runs the kaiten binary; its stdout.
fn kaiten(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .output()
        .expect("run kaiten");
    assert!(
        out.status.success(),
        "kaiten {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8")
}

#[test]
fn kaiten_talk_json_says_what_kaiten_claims_says() {
    for lang in ["en", "ja"] {
        let doc: serde_json::Value =
            serde_json::from_str(&kaiten(&["talk", "--json", "--no-timing", "--lang", lang]))
                .expect("kaiten talk --json is JSON");
        let entries = doc["entries"].as_array().expect("entries");
        let ids: Vec<&str> = entries.iter().map(|e| e["id"].as_str().unwrap()).collect();
        let order: Vec<&str> = REGISTRY.iter().map(|e| e.id).collect();
        assert_eq!(ids, order, "talk order");
        let mut by_clip: HashMap<String, serde_json::Value> = HashMap::new();
        for (entry, json) in REGISTRY.iter().zip(entries) {
            let want_kind = match entry.kind {
                Kind::Screen => "screen",
                Kind::Demo { .. } => "demo",
            };
            assert_eq!(json["kind"], want_kind, "{}", entry.id);
            assert_eq!(json["minutes"].as_f64(), Some(f64::from(entry.minutes)));
            let lang = Lang::parse(lang).unwrap();
            assert_eq!(json["title"], entry.title.of(lang));
            let claims: Vec<&str> = json["claims"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| c.as_str().unwrap())
                .collect();
            assert_eq!(claims, entry.claims.to_vec());
            assert_eq!(
                json["notes"].as_str(),
                Some(talk::notes(entry, measured(), lang).as_str())
            );
            let card = &json["card"];
            if want_kind == "screen" {
                assert!(card.is_null(), "{}", entry.id);
                continue;
            }
            let clip = card["clip"].as_str().expect("clip").to_string();
            assert!(["dance", "walk", "jump"].contains(&clip.as_str()));
            let rows = by_clip.entry(clip.clone()).or_insert_with(|| {
                serde_json::from_str(&kaiten(&[
                    "claims",
                    "--builtin",
                    &clip,
                    "--no-timing",
                    "--json",
                ]))
                .expect("kaiten claims --json is JSON")
            });
            let verdicts = card["verdicts"].as_object().expect("verdicts");
            assert_eq!(verdicts.len(), entry.claims.len(), "{}", entry.id);
            for (id, verdict) in verdicts {
                let row = rows["claims"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|r| r["id"] == id.as_str())
                    .unwrap_or_else(|| panic!("kaiten claims has no {id}"));
                assert_eq!(verdict, &row["verdict"], "{}: {id}", entry.id);
            }
            assert_eq!(card["text"], entry.claim().unwrap().of(lang));
            let weakest = ["does-not-hold", "conditional", "holds"]
                .into_iter()
                .find(|v| verdicts.values().any(|x| x == v));
            assert_eq!(card["verdict"].as_str(), weakest, "{}", entry.id);
            assert_eq!(
                card["condition"].is_null(),
                weakest.is_none_or(|v| v == "holds")
            );
        }
    }
}

/// The demo `id` as the talk opens it (its entry's constructor), with one update.
fn opening(id: &str) -> Box<dyn kaiten::demos::Demo> {
    let entry = REGISTRY.iter().find(|e| e.id == id).expect("in the talk");
    let mut demo = (entry.build)();
    demo.update(1.0 / 60.0);
    demo
}

/// `readout` of `demo` equals `figure` of claim `id`'s row on the dance.
fn same_figure(demo: &dyn kaiten::demos::Demo, readout: &str, id: &str, figure: &str) -> f64 {
    let want = row(Builtin::Dance, id).figure(figure).expect("figure");
    let got = demo.number(readout).expect("readout");
    assert!(
        (want - got).abs() <= 1e-9 * want.abs().max(got.abs()).max(1e-12),
        "{id}.{figure} = {want} but the opening's {readout} = {got}"
    );
    got
}

#[test]
fn ik_opens_where_its_claim_shows_and_r_is_the_far_from_lock_edge() {
    let mut ik = opening("ik");
    let euler = same_figure(
        &*ik,
        "euler-residual",
        claims::ids::IK_GIMBAL_TRAP,
        "euler-residual",
    );
    let expmap = same_figure(
        &*ik,
        "expmap-residual",
        claims::ids::IK_GIMBAL_TRAP,
        "expmap-residual",
    );
    // The claim at once: red stuck far off, white on the target (1 mm: the row's threshold).
    let reached = row(Builtin::Dance, claims::ids::IK_GIMBAL_TRAP).threshold(0);
    assert!(
        euler > 100.0 * reached && expmap <= reached,
        "{euler} / {expmap}"
    );
    // R, the key the card names: the clip's frame far from the lock, both reach their targets.
    assert!(ik.key(egui::Key::R));
    ik.update(1.0 / 60.0);
    assert!(ik.number("euler-residual").unwrap() <= reached);
    assert!(ik.number("expmap-residual").unwrap() <= reached);
    assert!(
        kaiten::demos::ik::ENTRY.claim().unwrap().en.contains("(R)"),
        "the card names the key"
    );
}

#[test]
fn averaging_opens_where_the_talks_form_wins_and_p_is_the_spread_edge() {
    let mut a = opening("averaging");
    let talk = same_figure(
        &*a,
        "log-space-off-karcher",
        claims::ids::BLEND_VS_QUATERNION_SUM,
        "talk-central",
    );
    let sum = same_figure(
        &*a,
        "weighted-sum-off-karcher",
        claims::ids::BLEND_VS_QUATERNION_SUM,
        "rough-central",
    );
    same_figure(
        &*a,
        "markley-off-karcher",
        claims::ids::BLEND_VS_MATRIX_SUM,
        "rough-central",
    );
    assert!(
        talk < sum,
        "the talk's form wins at the opening: {talk} vs {sum}"
    );
    assert!(a.key(egui::Key::P));
    let talk = same_figure(
        &*a,
        "log-space-off-karcher",
        claims::ids::BLEND_VS_QUATERNION_SUM,
        "talk-spread",
    );
    let sum = same_figure(
        &*a,
        "weighted-sum-off-karcher",
        claims::ids::BLEND_VS_QUATERNION_SUM,
        "rough-spread",
    );
    assert!(sum < talk, "P: the weighted sum wins: {sum} vs {talk}");
    for lang in [Lang::En, Lang::Ja] {
        let notes = kaiten::demos::averaging::ENTRY.notes.of(lang);
        assert!(notes.contains('P'), "the notes name the key: {notes}");
        let card = kaiten::demos::averaging::ENTRY.claim().unwrap().of(lang);
        assert!(card.contains("(P)"), "the card names the key: {card}");
    }
}

#[test]
fn compression_says_which_space_wins_on_its_clip_and_why() {
    let mut c = opening("compression");
    let start = std::time::Instant::now();
    while c.busy() {
        assert!(start.elapsed().as_secs() < 120, "the fits finish");
        std::thread::sleep(std::time::Duration::from_millis(2));
        c.update(0.0);
    }
    let id = claims::ids::PCA_EXPMAP_VS_EULER;
    // The slide's Euler is raw Euler, the one the headline names "raw Euler".
    let raw = same_figure(&*c, "euler-vertex-p99", id, "euler-vertex-p99");
    let expmap = same_figure(&*c, "expmap-vertex-p99", id, "expmap-vertex-p99");
    same_figure(
        &*c,
        "euler-unwrapped-vertex-p99",
        id,
        "unwrapped-euler-vertex-p99",
    );
    assert!(expmap < raw, "expmap {expmap} cm vs raw Euler {raw} cm");
    // Why: the card names how often the raw angles jump, and where unwrapped Euler wins.
    let pca = row(Builtin::Dance, id);
    let jumps = pca.figure("euler-jumps").expect("euler-jumps");
    assert!(jumps > 0.0 && pca.figure("unwrapped-euler-wins").unwrap() > 0.0);
    let entry = REGISTRY.iter().find(|e| e.id == "compression").unwrap();
    let card = Card::of(entry, measured()).expect("a demo's card");
    assert_eq!(card.verdict(), Some(Verdict::Conditional));
    for lang in [Lang::En, Lang::Ja] {
        let condition = card.condition(lang).expect("a condition");
        assert!(
            condition.contains(&format!("{jumps}")) && condition.contains("k = "),
            "{lang:?}: {condition}"
        );
    }
}
