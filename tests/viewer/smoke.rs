//! Every registered demo steps 300 fixed frames with every pose and readout finite, and the
//! registry is the talk, in its order. No GPU, no window.

use kaiten::demos::{Kind, REGISTRY, Shared};
use kaiten::readout::slug;
use kaiten::render::DrawData;
use kaiten::ui::Representation;

/// The talk's order (docs/viewer.md, "Demos"): its screens and demos, title to references.
const TALK_ORDER: [&str; 20] = [
    "title",
    "part1",
    "quiz",
    "playground",
    "orientation",
    "interpolation",
    "composition",
    "averaging",
    "part2",
    "fk-speed",
    "ik",
    "blend-space",
    "skinning",
    "smoothing",
    "compression",
    "rigid-body",
    "motion",
    "claims",
    "conclusion",
    "references",
];

#[test]
fn registry_ids_are_known_unique_and_in_talk_order() {
    let positions: Vec<usize> = REGISTRY
        .iter()
        .map(|e| {
            TALK_ORDER
                .iter()
                .position(|&id| id == e.id)
                .unwrap_or_else(|| panic!("demo id {:?} is not one of the talk's", e.id))
        })
        .collect();
    assert!(
        positions.windows(2).all(|w| w[0] < w[1]),
        "ids out of the talk's order: {positions:?}"
    );
    assert_eq!(
        positions.len(),
        TALK_ORDER.len(),
        "every screen of the talk is registered"
    );
    assert_eq!(REGISTRY[0].id, "title", "the title opens the talk");
}

#[test]
fn the_screens_are_the_talks_own_and_every_demo_has_a_claim() {
    for entry in REGISTRY {
        let screen = ["title", "part1", "part2", "conclusion", "references"].contains(&entry.id);
        match entry.kind {
            Kind::Screen => assert!(screen, "{} is a demo", entry.id),
            Kind::Demo { claim } => {
                assert!(!screen, "{} is a screen", entry.id);
                assert!(
                    claim.en.ends_with('.') && claim.ja.ends_with('。'),
                    "{}",
                    entry.id
                );
            }
        }
        assert!(
            !entry.notes.en.is_empty() && entry.minutes > 0.0,
            "{}",
            entry.id
        );
    }
}

#[test]
fn every_demo_stays_finite_for_300_frames() {
    for entry in REGISTRY {
        for representation in [Representation::Euler, Representation::Both] {
            let shared = Shared {
                representation,
                ..Shared::default()
            };
            let mut demo = (entry.build)();
            if let Some(t) = demo.timeline() {
                t.speed = 1.7; // cover more of each clip, including a wrap-around
            }
            for frame in 0..300 {
                demo.update(1.0 / 60.0);
                let mut draw = DrawData::default();
                demo.scene(&mut draw, &shared);
                // A text screen (the conclusion, the references) may have no 3D.
                assert!(
                    !draw.meshes.is_empty()
                        || !draw.lines.is_empty()
                        || matches!(entry.kind, Kind::Screen),
                    "{}: empty scene",
                    entry.id
                );
                assert!(
                    draw.is_finite(),
                    "{}: non-finite draw data at frame {frame}",
                    entry.id
                );
                let readouts = demo.readouts();
                for r in &readouts {
                    assert!(
                        r.value.is_finite(),
                        "{}: readout {} = {:?} at frame {frame}",
                        entry.id,
                        r.id,
                        r.value
                    );
                    assert_eq!(
                        slug(&r.id),
                        r.id,
                        "{}: readout ids are kebab-case",
                        entry.id
                    );
                }
                let mut ids: Vec<&str> = readouts.iter().map(|r| r.id.as_str()).collect();
                ids.sort_unstable();
                let n = ids.len();
                ids.dedup();
                assert_eq!(ids.len(), n, "{}: readout ids are unique", entry.id);
            }
        }
    }
}
