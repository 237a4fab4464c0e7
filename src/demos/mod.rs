//! The demos: one trait, one registry list, one file per demo.
//!
//! [`REGISTRY`] is the only list of what the talk shows, in its order: the title, Part 1
//! (quiz, playground, orientation, interpolation, composition, averaging), Part 2 (fk-speed,
//! ik, blend-space, smoothing, compression, rigid-body, motion, then the claims screen: the
//! talk's claims checked on the clip), the conclusion and the references. The five screens
//! around the demos ([`Kind::Screen`], [`screens`]) are entries like the demos, so the arrows,
//! `kaiten shot --all`, the recordings and the tests walk the whole talk. It feeds the sidebar,
//! the presenter keys (order), `kaiten --demo ID`, `kaiten shot --demo ID` / `--all`, the
//! snapshot tests and the smoke test; a new demo goes in at its place in that order, with its
//! claim (the title card) and speaker notes in its own string table.

pub mod averaging;
pub mod blend_space;
pub mod claims;
pub mod composition;
pub mod compression;
pub mod fk_speed;
pub mod ik;
pub mod interpolation;
pub mod lineup;
pub mod motion;
pub mod orientation;
pub mod playground;
pub mod quiz;
pub mod rigid_body;
pub mod screens;
pub mod smoothing;

use crate::mesh::MeshData;
use crate::mocap::Motion;
use crate::render::{DrawData, MeshKind, Ray};
use crate::rotation::EulerConvention;
use crate::text::Tr;
use crate::ui::{Readout, Representation, Timeline};
use glam::{DQuat, DVec3, Mat4, Vec3};

/// Where the bunny demos put their subject (above the grid).
pub const CENTRE: Vec3 = Vec3::new(0.0, 1.2, 0.0);
/// The bunny's own colour (linear), from the palette.
pub use crate::ui::palette::BUNNY;
/// Linear → egui colour, from the palette (demos call it as `super::egui_color`).
pub use crate::ui::palette::egui_color;
/// The tip of the bunny's nose in its model space (the bundled mesh, normalised to a unit
/// sphere, faces −X): the point whose path the interpolation and averaging demos trace.
pub const NOSE_IN_MODEL: DVec3 = DVec3::new(-0.746, 0.140, 0.212);

/// Draws the subject at `pos` with orientation `q` in `color` (alpha < 1: a ghost).
pub fn bunny(draw: &mut DrawData, q: DQuat, pos: Vec3, color: [f32; 4]) {
    draw.mesh(
        MeshKind::Subject,
        Mat4::from_rotation_translation(q.as_quat(), pos),
        color,
    );
}

/// The sphere around the box `(lo, hi)` grown by `pad` (a joint's radius), for [`Demo::extent`].
pub fn sphere_around((lo, hi): (Vec3, Vec3), pad: f32) -> (Vec3, f32) {
    ((lo + hi) * 0.5, (hi - lo).length() * 0.5 + pad)
}

/// The gimbal gizmo of `q` in `conv`. [`DrawData::gimbal`] wants intrinsic axes; an extrinsic
/// convention is the intrinsic one with axes and angles reversed, so it is converted here.
pub fn gimbal(draw: &mut DrawData, centre: Vec3, radius: f32, conv: EulerConvention, q: DQuat) {
    let angles = conv.extract(q).angles.as_vec3();
    let (axes, angles) = if conv.intrinsic {
        (conv.axes, angles.to_array())
    } else {
        let [a, b, c] = conv.axes;
        ([c, b, a], [angles.z, angles.y, angles.x])
    };
    draw.gimbal(centre, radius, axes.map(|a| a.unit().as_vec3()), angles);
}

/// A sphere of `radius` at `centre` (handles, nose dots, the translucent sphere paths lie on).
pub fn sphere(draw: &mut DrawData, centre: Vec3, radius: f32, color: [f32; 4]) {
    draw.mesh(
        MeshKind::Sphere,
        Mat4::from_scale_rotation_translation(Vec3::splat(radius), glam::Quat::IDENTITY, centre),
        color,
    );
}

/// The translucent sphere the nose paths and dots of a demo lie on.
pub fn nose_sphere(draw: &mut DrawData, radius: f32) {
    sphere(draw, CENTRE, radius, crate::ui::palette::NOSE_SPHERE);
}

/// The Euler convention picker and the Euler-angle key editor, from `ui/` (demos call them as
/// `super::convention_picker`, `super::euler_deg_editor`).
pub use crate::ui::widgets::{convention_picker, euler_deg_editor};

/// A key (or a group of keys doing one thing) a demo takes. [`Demo::keys`] is the one list:
/// the F1 overlay, the key list under the demo's readouts and README's key tables come from it, and a
/// test checks that the demo's [`Demo::key`] takes exactly these.
#[derive(Clone, Copy, Debug)]
pub struct DemoKey {
    /// The keys, e.g. `[J, L]` for a pair that nudges left and right.
    pub keys: &'static [egui::Key],
    /// What they do, in a few words.
    pub does: Tr,
}

impl DemoKey {
    /// `keys` do `does`.
    pub const fn new(keys: &'static [egui::Key], does: Tr) -> Self {
        Self { keys, does }
    }

    /// The keys as a person reads them: "J L", "[ ]", "P".
    pub fn names(&self) -> String {
        self.keys
            .iter()
            .map(|k| k.symbol_or_name())
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// State of the shell that every demo may read.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Shared {
    /// The global Euler / expmap / both switch (key E).
    pub representation: Representation,
    /// Wall-clock figures (timings) are hidden, so that the same state always draws the same
    /// picture: the snapshot tests' mode.
    pub deterministic: bool,
}

/// One demo. The shell calls, per frame: [`Demo::update`] (unless paused by the demo's own
/// timeline), then [`Demo::ui`] / [`Demo::bottom_ui`] inside the egui pass, then
/// [`Demo::scene`] for the 3D view.
pub trait Demo {
    /// Advances the simulation by `dt_secs`. Pure: no UI, no GPU, so tests can step it.
    fn update(&mut self, dt_secs: f32);

    /// Controls and explanations in the right-hand panel.
    fn ui(&mut self, ui: &mut egui::Ui, shared: &Shared);

    /// The bottom panel under the timeline (the F-curves), shown when [`Demo::timeline`] is
    /// `Some`. Default: nothing.
    fn bottom_ui(&mut self, _ui: &mut egui::Ui, _shared: &Shared) {}

    /// Pushes this frame's 3D content.
    fn scene(&self, draw: &mut DrawData, shared: &Shared);

    /// What the demo shows as figures, typed and with stable ids (the panel under the
    /// controls, `kaiten shot --readouts`, the tests); the smoke test checks they stay finite.
    fn readouts(&self) -> Vec<Readout> {
        Vec::new()
    }

    /// The number of readout `id` (a count as f64); the error lists the ids there are.
    fn number(&self, id: &str) -> Result<f64, String> {
        crate::ui::readouts::number(&self.readouts(), id)
    }

    /// The demo's playback, if it plays something (drives the bottom panel and Space).
    fn timeline(&mut self) -> Option<&mut Timeline> {
        None
    }

    /// True while the 3D view should be covered (the quiz before its reveal).
    fn view_hidden(&self) -> bool {
        false
    }

    /// The keys this demo takes ([`DemoKey`]); default: none.
    fn keys(&self) -> &'static [DemoKey] {
        &[]
    }

    /// A key the shell does not use itself; returns true if the demo used it. Takes exactly
    /// the keys of [`Demo::keys`].
    fn key(&mut self, _key: egui::Key) -> bool {
        false
    }

    /// The primary button went down over the 3D view along `ray`: pick something. Return true
    /// to capture the drag that may follow (the camera then does not orbit).
    fn pointer_pressed(&mut self, _ray: Ray) -> bool {
        false
    }

    /// The pointer moved while a drag captured by [`Demo::pointer_pressed`] goes on.
    fn pointer_dragged(&mut self, _ray: Ray) {}

    /// True while background work the demo will show is running (a benchmark, a PCA fit);
    /// `kaiten shot` keeps drawing frames until it is done. Default: never busy.
    fn busy(&self) -> bool {
        false
    }

    /// A motion file was opened (command line or drag and drop); return true if this demo
    /// shows it. Every demo is offered the file; the shell stays on the current demo if it took
    /// it and otherwise switches to the last that did (the motion viewer closes the registry).
    /// Every demo gets it but only the one on show is updated, so keep this cheap: record the
    /// clip, and start heavy work (a fit, a filter run) at the next [`Demo::update`].
    fn open_motion(&mut self, _motion: &Motion, _name: &str) -> bool {
        false
    }

    /// An OBJ was opened and is now the subject mesh of the 3D view; demos that compute with
    /// the subject's geometry (not just draw it) take it from here. Default: nothing.
    fn open_mesh(&mut self, _mesh: &MeshData) {}

    /// A sphere (centre, radius) around everything the demo will show, e.g. its clip over every
    /// frame, which framing (first show, F, a new file) fits into the view whole; default
    /// `None`: the current frame's [`DrawData::bounds`].
    fn extent(&self) -> Option<(Vec3, f32)> {
        None
    }

    /// True (once) when the demo's content changed size, e.g. a crowd grew: the shell then
    /// frames the camera on it as on first show. Default: never.
    fn take_reframe(&mut self) -> bool {
        false
    }
}

/// What a registry entry is.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    /// A screen of the talk around the demos (title, part openers, conclusion, references):
    /// drawn as a slide, no side panels ([`screens`]).
    Screen,
    /// A live demo, opened by a title card with the slide's `claim`: one sentence, the one
    /// its headline readouts answer.
    Demo {
        /// The claim.
        claim: Tr,
    },
}

/// A registry entry: the stable id, the sidebar title, what it is, the presenter's notes and
/// pacing, and the constructor.
pub struct Entry {
    /// Short kebab-case id (`--demo`, snapshot file names).
    pub id: &'static str,
    /// Title for the sidebar.
    pub title: Tr,
    /// A screen or a demo (with its claim).
    pub kind: Kind,
    /// The speaker notes of the presenter's window: what to show, which keys, the figure to
    /// point at, the caveat to mention.
    pub notes: Tr,
    /// The time the talk gives this entry, in minutes (the presenter's pacing timer).
    pub minutes: f32,
    /// Builds the demo.
    pub build: fn() -> Box<dyn Demo>,
}

impl Entry {
    /// The claim of a demo's title card; `None` for a screen.
    pub fn claim(&self) -> Option<Tr> {
        match self.kind {
            Kind::Demo { claim } => Some(claim),
            Kind::Screen => None,
        }
    }
}

crate::text::table! {
    /// The demos' titles (the sidebar, F1, the window title).
    pub TEXT: Strings {
        quiz: "Quiz: guess the rotation", "クイズ: この回転は？";
        playground: "Playground: every representation", "プレイグラウンド: すべての表現";
        orientation: "Orientation vs rotation", "姿勢と回転";
        interpolation: "Interpolation", "補間";
        composition: "Composition by addition", "加算による合成";
        averaging: "Blending N orientations", "N 個の姿勢のブレンド";
        fk_speed: "FK speed: 16 vs 7 floats", "順運動学 (FK) の速度: float 16 個 対 7 個";
        ik: "Jacobian IK: Euler vs expmap", "ヤコビアン IK: オイラー角 対 expmap";
        blend_space: "Blend space: sequences on a plane", "ブレンドスペース: 平面上のシーケンス";
        smoothing: "Smoothing: Euler vs expmap", "平滑化: オイラー角 対 expmap";
        compression: "PCA compression", "主成分分析 (PCA) による圧縮";
        rigid_body: "Rigid body: the flip", "剛体: 反転";
        motion: "Motion viewer", "モーションビューア";
        title: "Title", "タイトル";
        claims: "Claims, checked", "講演の主張を検証する";
    }
}

/// The whole talk, in its order: the title, Part 1 and its demos, Part 2 and its demos, the
/// conclusion and the references.
pub const REGISTRY: &[Entry] = &[
    Entry {
        id: "title",
        title: TEXT.title,
        kind: Kind::Screen,
        notes: screens::TEXT.notes_title,
        minutes: 1.0,
        build: || Box::new(screens::Title::new()),
    },
    Entry {
        id: "part1",
        title: screens::TEXT.part1,
        kind: Kind::Screen,
        notes: screens::TEXT.notes_part1,
        minutes: 0.5,
        build: || Box::new(screens::Section::new(screens::Part::One)),
    },
    Entry {
        id: "quiz",
        title: TEXT.quiz,
        kind: Kind::Demo {
            claim: quiz::TEXT.claim,
        },
        notes: quiz::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(quiz::Quiz::new()),
    },
    Entry {
        id: "playground",
        title: TEXT.playground,
        kind: Kind::Demo {
            claim: playground::TEXT.claim,
        },
        notes: playground::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(playground::Playground::new()),
    },
    Entry {
        id: "orientation",
        title: TEXT.orientation,
        kind: Kind::Demo {
            claim: orientation::TEXT.claim,
        },
        notes: orientation::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(orientation::OrientationDemo::new()),
    },
    Entry {
        id: "interpolation",
        title: TEXT.interpolation,
        kind: Kind::Demo {
            claim: interpolation::TEXT.claim,
        },
        notes: interpolation::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(interpolation::Interpolation::new()),
    },
    Entry {
        id: "composition",
        title: TEXT.composition,
        kind: Kind::Demo {
            claim: composition::TEXT.claim,
        },
        notes: composition::TEXT.speaker_notes,
        minutes: 2.5,
        build: || Box::new(composition::Composition::new()),
    },
    Entry {
        id: "averaging",
        title: TEXT.averaging,
        kind: Kind::Demo {
            claim: averaging::TEXT.claim,
        },
        notes: averaging::TEXT.speaker_notes,
        minutes: 2.5,
        build: || Box::new(averaging::Averaging::new()),
    },
    Entry {
        id: "part2",
        title: screens::TEXT.part2,
        kind: Kind::Screen,
        notes: screens::TEXT.notes_part2,
        minutes: 0.5,
        build: || Box::new(screens::Section::new(screens::Part::Two)),
    },
    Entry {
        id: "fk-speed",
        title: TEXT.fk_speed,
        kind: Kind::Demo {
            claim: fk_speed::TEXT.claim,
        },
        notes: fk_speed::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(fk_speed::FkSpeed::new()),
    },
    Entry {
        id: "ik",
        title: TEXT.ik,
        kind: Kind::Demo {
            claim: ik::TEXT.claim,
        },
        notes: ik::TEXT.speaker_notes,
        minutes: 4.0,
        build: || Box::new(ik::IkDemo::new()),
    },
    Entry {
        id: "blend-space",
        title: TEXT.blend_space,
        kind: Kind::Demo {
            claim: blend_space::TEXT.claim,
        },
        notes: blend_space::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(blend_space::BlendSpaceDemo::new()),
    },
    Entry {
        id: "smoothing",
        title: TEXT.smoothing,
        kind: Kind::Demo {
            claim: smoothing::TEXT.claim,
        },
        notes: smoothing::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(smoothing::SmoothingDemo::new()),
    },
    Entry {
        id: "compression",
        title: TEXT.compression,
        kind: Kind::Demo {
            claim: compression::TEXT.claim,
        },
        notes: compression::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(compression::CompressionDemo::new()),
    },
    Entry {
        id: "rigid-body",
        title: TEXT.rigid_body,
        kind: Kind::Demo {
            claim: rigid_body::TEXT.claim,
        },
        notes: rigid_body::TEXT.speaker_notes,
        minutes: 3.0,
        build: || Box::new(rigid_body::RigidBodyDemo::new()),
    },
    Entry {
        id: "motion",
        title: TEXT.motion,
        kind: Kind::Demo {
            claim: motion::TEXT.claim,
        },
        notes: motion::TEXT.speaker_notes,
        minutes: 1.0,
        build: || Box::new(motion::MotionViewer::new()),
    },
    Entry {
        id: "claims",
        title: TEXT.claims,
        kind: Kind::Demo {
            claim: crate::claims::text::TEXT.claim,
        },
        notes: crate::claims::text::TEXT.speaker_notes,
        minutes: 2.0,
        build: || Box::new(claims::ClaimsDemo::new()),
    },
    Entry {
        id: "conclusion",
        title: screens::TEXT.conclusion,
        kind: Kind::Screen,
        notes: screens::TEXT.notes_conclusion,
        minutes: 2.0,
        build: || Box::new(screens::Conclusion),
    },
    Entry {
        id: "references",
        title: screens::TEXT.references,
        kind: Kind::Screen,
        notes: screens::TEXT.notes_references,
        minutes: 1.0,
        build: || Box::new(screens::References),
    },
];

/// Index in [`REGISTRY`] of the entry `id`.
pub fn index_of(id: &str) -> Option<usize> {
    REGISTRY.iter().position(|e| e.id == id)
}

/// "title, part1, quiz, …", for error messages.
pub fn ids() -> String {
    REGISTRY.iter().map(|e| e.id).collect::<Vec<_>>().join(", ")
}

/// The number a presenter calls a demo by (1 for the quiz): its place among the demos, the
/// screens not counted (the digit keys and the demo list use it); `None` for a screen or an
/// unknown id.
pub fn demo_number(id: &str) -> Option<usize> {
    REGISTRY
        .iter()
        .filter(|e| matches!(e.kind, Kind::Demo { .. }))
        .position(|e| e.id == id)
        .map(|i| i + 1)
}
