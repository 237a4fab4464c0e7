//! The talk's own screens around the demos: the title, the openers of Part 1 (representations)
//! and Part 2 (character animation), the conclusion and the references. They are registry
//! entries like the demos ([`Kind::Screen`]), drawn as slides: no side panels, the
//! screen's text over its live 3D view (the bunny turning, the dance playing), all of it from
//! the string table.

use super::demo::{Demo, Entry, Kind, Shared};
use super::scene::CENTRE;
use crate::anim::fk;
use crate::claims::{Verdict, ids};
use crate::mocap::procedural::Builtin;
use crate::mocap::{Motion, Wrap, procedural};
use crate::render::DrawData;
use crate::text::Tr;
use crate::ui::palette::BUNNY;
use crate::ui::palette::{EULER_RED, EXPMAP_WHITE, JOINT_RADIUS_FACTOR, egui_color};
use glam::{DQuat, DVec3, Vec3};

crate::text::table! {
    /// The talk screens' strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Title", "タイトル";
        title_ja: "3次元回転を極める", "3次元回転を極める";
        subtitle_ja: "1歩進んだキャラクターアニメーションプログラミング", "1歩進んだキャラクターアニメーションプログラミング";
        title_en: "Mastering 3D rotation: character-animation programming, one step further",
            "Mastering 3D rotation: character-animation programming, one step further";
        author: "Tomohiko Mukai · Square Enix", "スクウェア・エニックス 向井 智彦";
        live: "kaiten 回転: the talk's demos, live · → to begin", "kaiten 回転: 講演のデモをライブで · → で開始";
        part1: "Part 1: representations", "第1部: 回転の表現";
        part1_lead: "Orientation and rotation, and what each representation is good at.",
            "姿勢と回転、そしてそれぞれの表現の得意なこと。";
        part2: "Part 2: character animation", "第2部: キャラクターアニメーション";
        part2_lead: "Bones are rigid: an offset and a rotation. FK, IK, blending, filters, compression and dynamics.",
            "ボーンは剛体: オフセットと回転。FK、IK、ブレンド、フィルタ、圧縮、動力学。";
        conclusion: "Conclusion", "まとめ";
        point_universal: "There is no universal representation: choose one per situation, and compromise.",
            "万能な表現はない: 状況ごとに選び、妥協する。";
        point_expmap: "Expmap suits rotation, angular velocity and angular acceleration.",
            "expmap は回転、角速度、角加速度に向いている。";
        point_others: "Matrix, axis-angle and Euler angles still win in places.",
            "回転行列、軸角、オイラー角にもまだ勝る場面がある。";
        suggested: "Suggested use", "使い分けの提案";
        col_representation: "representation", "表現";
        col_use: "use it for", "用途";
        col_shown: "shown in", "デモ";
        euler: "Euler angles", "オイラー角";
        euler_use: "numeric UI: the numbers a person reads and types", "数値 UI: 人が読み、入力する数値";
        quaternion: "quaternion", "クォータニオン";
        quaternion_use: "the pose at run time: slerp, composition, half a matrix's bytes per pose", "実行時の姿勢: slerp、合成、回転行列の半分のバイト数";
        matrix: "rotation matrix", "回転行列";
        matrix_use: "rotating many vectors, composing on hardware; for FK speed, time your own memory layout", "多数のベクトルの回転、ハードウェアでの合成。FK の速度は自分のメモリ配置で計測する";
        rests_on: "verdicts it rests on", "根拠の判定";
        axis_angle: "axis-angle", "軸角";
        axis_angle_use: "optimisation, then convert to a quaternion", "最適化してからクォータニオンに変換";
        expmap: "expmap (rotation vector)", "expmap (回転ベクトル)";
        expmap_use: "storage, IK, blending, smoothing, PCA, angular velocity and acceleration",
            "保存、IK、ブレンド、平滑化、主成分分析 (PCA)、角速度と角加速度";
        references: "References", "参考文献";
        ref_alexa: "Marc Alexa, “Linear Combination of Transformations”, SIGGRAPH 2002",
            "Marc Alexa, “Linear Combination of Transformations”, SIGGRAPH 2002";
        ref_errors: "“Errors and Omissions in Marc Alexa's Linear Combination of Transformations” (its critique)",
            "“Errors and Omissions in Marc Alexa's Linear Combination of Transformations” (その批判)";
        ref_primer: "Fletcher Dunn, Ian Parberry, “3D Math Primer for Graphics and Game Development”",
            "Fletcher Dunn, Ian Parberry, “3D Math Primer for Graphics and Game Development”";
        ref_lee: "Jehee Lee, “Representing Rotations and Orientations in Geometric Computing”, IEEE CG&A 2008",
            "Jehee Lee, “Representing Rotations and Orientations in Geometric Computing”, IEEE CG&A 2008";
        ref_cmu: "CMU Graphics Lab Motion Capture Database, mocap.cs.cmu.edu (the dance motions)",
            "CMU Graphics Lab Motion Capture Database, mocap.cs.cmu.edu (ダンスのモーション)";
        ref_bunny: "The Stanford bunny: the Stanford 3D Scanning Repository",
            "Stanford bunny: Stanford 3D Scanning Repository";
        notes_title: "Introduce the talk and yourself. Both titles are on screen; the bunny turning is live. → starts Part 1.",
            "講演と自己紹介。日英のタイトルを表示、回るバニーはライブ描画。→ で第1部へ。";
        notes_part1: "Part 1 is about representations: orientation vs rotation, then each representation's trade-offs. Six demos follow.",
            "第1部は回転の表現: 姿勢と回転の違い、そして各表現の得失。この後 6 つのデモ。";
        notes_part2: "Part 2 applies it to characters: FK speed, IK, blending, smoothing, compression, rigid bodies. The dance in the background is the clip most demos use.",
            "第2部はキャラクターへの応用: FK の速度、IK、ブレンド、平滑化、圧縮、剛体。背景のダンスは多くのデモで使うクリップ。";
        notes_conclusion: "Read the three points, then the table row by row; the third column names the demos that measured it, the last counts the verdicts of the claims it rests on (the lines above name those that do not simply hold). Caveat: the numbers are this clip's, not universal.",
            "3 つの要点を読み、表を 1 行ずつ。3 列目はそれを計測したデモ、最後の列は根拠となる主張の判定の数 (単に成り立つのではない主張は上の行に名前がある)。注意: 数値はこのクリップのもので、普遍ではない。";
        notes_references: "Thank the audience. The CMU data and the bunny are free to use; the references are where the maths comes from.",
            "聴衆に感謝。CMU のデータとバニーは自由に使える。数学の出典は参考文献に。";
    }
}

/// Length of a screen's recording, in seconds.
pub const SCREEN_SECS: f32 = 4.0;

/// A screen's registry entry: no claim, no keys, the screens' one string table.
const fn screen(
    id: &'static str,
    title: Tr,
    notes: Tr,
    minutes: f32,
    claims: &'static [&'static str],
    build: fn() -> Box<dyn Demo>,
) -> Entry {
    Entry {
        id,
        title,
        kind: Kind::Screen,
        notes,
        minutes,
        claims,
        clip: Builtin::Dance,
        keys: &[],
        // The screens need no hands: a few seconds of the slide, its 3D view live behind it.
        script: super::script::Script::still(SCREEN_SECS),
        build,
        strings: || TEXT.entries(),
    }
}

/// The title screen.
pub const TITLE: Entry = screen("title", TEXT.title, TEXT.notes_title, 1.0, &[], || {
    Box::new(Title::new())
});
/// Part 1's opener.
pub const PART1: Entry = screen("part1", TEXT.part1, TEXT.notes_part1, 0.5, &[], || {
    Box::new(Section::new(Part::One))
});
/// Part 2's opener.
pub const PART2: Entry = screen("part2", TEXT.part2, TEXT.notes_part2, 0.5, &[], || {
    Box::new(Section::new(Part::Two))
});
/// The conclusion.
pub const CONCLUSION: Entry = screen(
    "conclusion",
    TEXT.conclusion,
    TEXT.notes_conclusion,
    2.0,
    &CONCLUSION_CLAIMS,
    || Box::new(Conclusion),
);
/// The references.
pub const REFERENCES: Entry = screen(
    "references",
    TEXT.references,
    TEXT.notes_references,
    1.0,
    &[],
    || Box::new(References),
);

/// Size in points of a slide's heading (the stage zoom scales it with the window).
const HEADING_PT: f32 = 40.0;
/// Size in points of a slide's body lines.
const BODY_PT: f32 = 22.0;

/// A line of slide text of `size` points in `colour`, wrapped to the slide.
fn line(ui: &mut egui::Ui, text: &str, size: f32, colour: egui::Color32) {
    crate::ui::wrap::wrapped(ui, egui::RichText::new(text).size(size).color(colour));
}

/// The bunny turning slowly about the vertical (a tilted spin, so it reads as 3D), at `at`.
fn turning_bunny(draw: &mut DrawData, secs: f32, at: Vec3) {
    let q = DQuat::from_axis_angle(DVec3::Y, f64::from(secs) * 0.6)
        * DQuat::from_axis_angle(DVec3::X, 0.25);
    super::scene::bunny(draw, q, at, BUNNY);
}

/// How far right of the framed centre a section screen puts its subject, in the subject's
/// radii: the screen's text lists its demos down the left side.
const STAGE_RIGHT: f32 = 1.2;

/// `title`: the talk's title in both languages, the speaker, and the bunny turning.
pub struct Title {
    secs: f32,
}

impl Title {
    /// The title screen at time 0.
    pub fn new() -> Self {
        Self { secs: 0.0 }
    }
}

impl Default for Title {
    fn default() -> Self {
        Self::new()
    }
}

impl Demo for Title {
    fn update(&mut self, dt_secs: f32) {
        self.secs += dt_secs;
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        ui.vertical_centered(|ui| {
            line(
                ui,
                TEXT.title_ja.get(),
                HEADING_PT * 1.3,
                egui::Color32::WHITE,
            );
            line(
                ui,
                TEXT.subtitle_ja.get(),
                BODY_PT,
                egui::Color32::LIGHT_GRAY,
            );
            ui.add_space(BODY_PT * 0.5);
            line(ui, TEXT.title_en.get(), BODY_PT, egui::Color32::LIGHT_GRAY);
        });
        ui.with_layout(egui::Layout::bottom_up(egui::Align::Center), |ui| {
            line(ui, TEXT.live.get(), BODY_PT * 0.7, egui::Color32::GRAY);
            line(ui, TEXT.author.get(), BODY_PT * 1.2, egui::Color32::WHITE);
        });
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        turning_bunny(draw, self.secs, CENTRE);
    }
}

/// Which part of the talk a section screen opens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// Representations: the bunny demos.
    One,
    /// Character animation: the skeleton demos.
    Two,
}

/// `part1` / `part2`: the part's title, one line on what it is about and the screens it holds
/// (from the registry, up to the next screen); behind them the bunny (Part 1) or the built-in
/// dance (Part 2), live.
pub struct Section {
    part: Part,
    secs: f32,
    /// Part 2's dancer and its joint positions now.
    dance: Option<(Motion, Vec<Vec3>, Vec<Option<usize>>)>,
    /// What the camera frames: the subject (over the whole dance) and the room left of it for
    /// the text.
    extent: (Vec3, f32),
}

impl Section {
    /// The opener of `part`.
    pub fn new(part: Part) -> Self {
        let dance = (part == Part::Two).then(|| {
            let motion = procedural::dance();
            let parents = motion.skeleton.point_parents();
            (motion, Vec::new(), parents)
        });
        // The bunny is normalised to a unit sphere; the dancer is about its body height tall,
        // centred where the dance is over every frame.
        let (centre, radius) = match &dance {
            Some((motion, _, _)) => {
                let half = motion.skeleton.body_height() * 0.55;
                fk::clip_box(&motion.skeleton, &motion.clip, false)
                    .map_or((CENTRE, half), |(lo, hi)| ((lo + hi) * 0.5, half))
            }
            None => (CENTRE, 1.0),
        };
        let mut section = Self {
            part,
            secs: 0.0,
            dance,
            extent: (centre, radius * (1.0 + STAGE_RIGHT)),
        };
        section.update(0.0);
        section
    }

    /// Where the subject is moved to: right of the framed centre (the camera looks down −Z,
    /// so +X is to the right).
    fn shift(&self) -> Vec3 {
        Vec3::X * self.extent.1 * STAGE_RIGHT / (1.0 + STAGE_RIGHT)
    }

    /// The registry id of this section screen.
    fn id(&self) -> &'static str {
        match self.part {
            Part::One => PART1.id,
            Part::Two => PART2.id,
        }
    }
}

impl Demo for Section {
    fn update(&mut self, dt_secs: f32) {
        self.secs += dt_secs;
        let shift = self.shift();
        if let Some((motion, positions, _)) = &mut self.dance {
            let pose = motion.clip.sample(self.secs, Wrap::Loop);
            *positions = fk::world_positions(&motion.skeleton, pose.view());
            for p in positions.iter_mut() {
                *p += shift;
            }
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let (heading, lead) = match self.part {
            Part::One => (TEXT.part1, TEXT.part1_lead),
            Part::Two => (TEXT.part2, TEXT.part2_lead),
        };
        line(ui, heading.get(), HEADING_PT, egui::Color32::WHITE);
        line(ui, lead.get(), BODY_PT, egui::Color32::LIGHT_GRAY);
        ui.add_space(BODY_PT * 0.5);
        let talk = shared.talk;
        let start = talk.index_of(self.id()).map_or(0, |i| i + 1);
        for entry in talk[start..]
            .iter()
            .take_while(|e| matches!(e.kind, Kind::Demo { .. }))
        {
            let number = talk.demo_number(entry.id).unwrap_or(0);
            line(
                ui,
                &format!("{number}  {}", entry.title.get()),
                BODY_PT,
                egui::Color32::WHITE,
            );
        }
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        match &self.dance {
            Some((motion, positions, parents)) => {
                let height = motion.skeleton.body_height();
                draw.grid_spacing = Some(height / 4.0);
                draw.skeleton(
                    positions,
                    parents,
                    EXPMAP_WHITE,
                    height * JOINT_RADIUS_FACTOR,
                    None,
                );
            }
            None => turning_bunny(draw, self.secs, CENTRE + self.shift()),
        }
    }

    fn extent(&self) -> Option<(Vec3, f32)> {
        Some(self.extent)
    }
}

/// One row of the suggested-use table: the representation, what to use it for, the registry
/// ids of the demos that measure it and the claims its advice rests on (their verdicts are
/// shown under it).
pub struct Use {
    /// The representation.
    pub name: Tr,
    /// What to use it for.
    pub use_for: Tr,
    /// The demos that show it.
    pub shown_in: &'static [&'static str],
    /// The claims the advice rests on ([`crate::claims::ids`]).
    pub rests_on: &'static [&'static str],
}

/// The claims the conclusion's rows rest on, each once, in the rows' order (the conclusion
/// entry's [`Entry::claims`]; a test checks it is the union of [`SUGGESTED`]'s).
pub const CONCLUSION_CLAIMS: [&str; 13] = [
    ids::GIMBAL_LOCK,
    ids::EULER_LEAVES_ARC,
    ids::SLERP_CONSTANT_SPEED,
    ids::COMPOSITION_ORDER,
    ids::FK_POSE_BYTES,
    ids::IK_GIMBAL_TRAP,
    ids::BLEND_VS_MATRIX_SUM,
    ids::BLEND_VS_QUATERNION_SUM,
    ids::BLEND_VS_EXPMAP_SUM,
    ids::BLEND_RAW_EULER,
    ids::SMOOTHING_WRAPS,
    ids::PCA_EXPMAP_VS_EULER,
    ids::RIGID_BODY_MOMENTUM,
];

/// The talk's suggested use, one row per representation.
pub const SUGGESTED: [Use; 5] = [
    Use {
        name: TEXT.euler,
        use_for: TEXT.euler_use,
        shown_in: &["quiz", "playground"],
        rests_on: &[ids::GIMBAL_LOCK, ids::EULER_LEAVES_ARC],
    },
    Use {
        name: TEXT.quaternion,
        use_for: TEXT.quaternion_use,
        shown_in: &["interpolation", "composition", "fk-speed"],
        rests_on: &[
            ids::SLERP_CONSTANT_SPEED,
            ids::COMPOSITION_ORDER,
            ids::FK_POSE_BYTES,
        ],
    },
    Use {
        name: TEXT.matrix,
        use_for: TEXT.matrix_use,
        shown_in: &["playground", "fk-speed"],
        rests_on: &[ids::COMPOSITION_ORDER],
    },
    Use {
        name: TEXT.axis_angle,
        use_for: TEXT.axis_angle_use,
        shown_in: &["ik"],
        rests_on: &[ids::IK_GIMBAL_TRAP],
    },
    Use {
        name: TEXT.expmap,
        use_for: TEXT.expmap_use,
        shown_in: &[
            "ik",
            "blend-space",
            "smoothing",
            "compression",
            "rigid-body",
        ],
        rests_on: &[
            ids::IK_GIMBAL_TRAP,
            ids::BLEND_VS_MATRIX_SUM,
            ids::BLEND_VS_QUATERNION_SUM,
            ids::BLEND_VS_EXPMAP_SUM,
            ids::BLEND_RAW_EULER,
            ids::SMOOTHING_WRAPS,
            ids::PCA_EXPMAP_VS_EULER,
            ids::RIGID_BODY_MOMENTUM,
        ],
    },
];

/// `conclusion`: the talk's three closing points and its suggested-use table, each row with
/// the demos that measured it.
#[derive(Default)]
pub struct Conclusion;

impl Demo for Conclusion {
    fn update(&mut self, _dt_secs: f32) {}

    fn ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        line(ui, TEXT.conclusion.get(), HEADING_PT, egui::Color32::WHITE);
        let red = egui_color(EULER_RED);
        let white = egui_color(EXPMAP_WHITE);
        line(ui, TEXT.point_universal.get(), BODY_PT, red);
        line(ui, TEXT.point_expmap.get(), BODY_PT, white);
        line(ui, TEXT.point_others.get(), BODY_PT, white);
        ui.add_space(BODY_PT * 0.6);
        line(
            ui,
            TEXT.suggested.get(),
            BODY_PT * 1.1,
            egui::Color32::WHITE,
        );
        let small = BODY_PT * 0.8;
        // Fixed shares of the slide's width, so the columns line up and the middle one wraps.
        let width = ui.available_width();
        let widths = [
            width * 0.22,
            width * 0.46,
            width * 0.12,
            width * 0.2 - small,
        ];
        // A row: each cell its lines (text, colour, size), top-aligned.
        let row = |ui: &mut egui::Ui, cells: [Vec<(String, egui::Color32, f32)>; 4]| {
            ui.horizontal_top(|ui| {
                for (lines, w) in cells.into_iter().zip(widths) {
                    ui.allocate_ui(egui::vec2(w.max(1.0), 0.0), |ui| {
                        ui.set_width(w.max(1.0));
                        ui.spacing_mut().item_spacing.y = 0.0;
                        for (text, colour, size) in lines {
                            let text = egui::RichText::new(text).size(size).color(colour);
                            crate::ui::wrap::wrapped(ui, text);
                        }
                    });
                }
            });
        };
        let grey = egui::Color32::GRAY;
        let cell = |text: &str, colour| vec![(text.to_string(), colour, small)];
        row(
            ui,
            [
                cell(TEXT.col_representation.get(), grey),
                cell(TEXT.col_use.get(), grey),
                cell(TEXT.col_shown.get(), grey),
                cell(TEXT.rests_on.get(), grey),
            ],
        );
        let lang = crate::text::lang();
        for use_row in &SUGGESTED {
            ui.separator();
            let shown = use_row
                .shown_in
                .iter()
                .filter_map(|id| shared.talk.demo_number(id))
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ");
            // The verdicts of the claims the row rests on, measured on the conclusion's clip,
            // counted per verdict (the notes and `kaiten talk --json` name them).
            let claims: Vec<_> = use_row
                .rests_on
                .iter()
                .map(|id| super::talk::ClaimShown::of(id, CONCLUSION.clip, &shared.claims))
                .collect();
            let mut verdicts: Vec<(String, egui::Color32, f32)> = Vec::new();
            for verdict in [
                Some(Verdict::Holds),
                Some(Verdict::Conditional),
                Some(Verdict::DoesNotHold),
                None,
            ] {
                let n = claims.iter().filter(|c| c.verdict == verdict).count();
                if let Some(first) = claims.iter().find(|c| c.verdict == verdict) {
                    let colour = verdict.map_or(grey, super::claims::verdict_color);
                    verdicts.push((
                        format!("{n} {}", first.verdict_text(lang)),
                        colour,
                        small * 0.8,
                    ));
                }
            }
            row(
                ui,
                [
                    cell(use_row.name.get(), egui::Color32::WHITE),
                    cell(use_row.use_for.get(), egui::Color32::LIGHT_GRAY),
                    cell(&shown, egui::Color32::LIGHT_GRAY),
                    verdicts,
                ],
            );
        }
    }

    fn scene(&self, _draw: &mut DrawData, _shared: &Shared) {}
}

/// `references`: the talk's references and the data kaiten uses.
#[derive(Default)]
pub struct References;

impl Demo for References {
    fn update(&mut self, _dt_secs: f32) {}

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        line(ui, TEXT.references.get(), HEADING_PT, egui::Color32::WHITE);
        for reference in [
            TEXT.ref_alexa,
            TEXT.ref_errors,
            TEXT.ref_primer,
            TEXT.ref_lee,
            TEXT.ref_cmu,
            TEXT.ref_bunny,
        ] {
            ui.add_space(BODY_PT * 0.3);
            line(ui, reference.get(), BODY_PT, egui::Color32::LIGHT_GRAY);
        }
    }

    fn scene(&self, _draw: &mut DrawData, _shared: &Shared) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demos::REGISTRY;

    /// The conclusion entry names exactly the claims its rows rest on.
    #[test]
    fn the_conclusion_lists_the_claims_its_rows_rest_on() {
        let mut union: Vec<&str> = Vec::new();
        for row in &SUGGESTED {
            for id in row.rests_on {
                if !union.contains(id) {
                    union.push(id);
                }
            }
        }
        assert_eq!(union, CONCLUSION_CLAIMS.to_vec());
        assert_eq!(CONCLUSION.claims, &CONCLUSION_CLAIMS[..]);
        for id in union {
            assert!(crate::claims::ids::ALL.contains(&id), "{id}");
        }
    }

    #[test]
    fn the_sections_list_the_demos_up_to_the_next_screen() {
        let part1 = REGISTRY.index_of(PART1.id).unwrap();
        let part2 = REGISTRY.index_of(PART2.id).unwrap();
        assert_eq!(REGISTRY[part1 + 1].id, crate::demos::quiz::ENTRY.id);
        assert!(matches!(REGISTRY[part2 - 1].kind, Kind::Demo { .. }));
        assert_eq!(REGISTRY[part2 + 1].id, crate::demos::fk_speed::ENTRY.id);
    }

    #[test]
    fn part_two_dances_and_part_one_turns_the_bunny() {
        let mut two = Section::new(Part::Two);
        let mut before = DrawData::default();
        two.scene(&mut before, &Shared::default());
        two.update(0.5);
        let mut after = DrawData::default();
        two.scene(&mut after, &Shared::default());
        assert!(before.meshes.len() > 20, "a skeleton of joints and bones");
        assert_ne!(before.meshes, after.meshes, "the dance plays");
        let one = Section::new(Part::One);
        let mut bunny = DrawData::default();
        one.scene(&mut bunny, &Shared::default());
        assert_eq!(bunny.meshes.len(), 1);
    }

    #[test]
    fn every_suggested_use_row_names_demos_that_exist() {
        for row in &SUGGESTED {
            for id in row.shown_in {
                assert!(crate::demos::REGISTRY.demo_number(id).is_some(), "{id}");
            }
        }
    }
}
