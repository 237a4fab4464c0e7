//! The talk's own screens around the demos: the title, the openers of Part 1 (representations)
//! and Part 2 (character animation), the conclusion and the references. They are registry
//! entries like the demos ([`Kind::Screen`]), drawn as slides: no side panels, the
//! screen's text over its live 3D view (the bunny turning, the dance playing), all of it from
//! the string table.

use super::demo::{Demo, Entry, Kind, Shared};
use super::scene::CENTRE;
use crate::anim::fk;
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
        author: "Tomohiko Mukai · Square Enix", "向井 智彦 · スクウェア・エニックス";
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
        quaternion: "quaternion", "クォータニオン (四元数)";
        quaternion_use: "the pose at run time: slerp, composition, FK", "実行時の姿勢: slerp、合成、FK";
        matrix: "rotation matrix", "回転行列";
        matrix_use: "rotating many vectors, composing on hardware", "多数のベクトルの回転、ハードウェアでの合成";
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
        notes_conclusion: "Read the three points, then the table row by row; the last column names the demo that measured it. Caveat: the numbers are this clip's, not universal.",
            "3 つの要点を読み、表を 1 行ずつ。最後の列はそれを計測したデモ。注意: 数値はこのクリップのもので、普遍ではない。";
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
    build: fn() -> Box<dyn Demo>,
) -> Entry {
    Entry {
        id,
        title,
        kind: Kind::Screen,
        notes,
        minutes,
        keys: &[],
        // The screens need no hands: a few seconds of the slide, its 3D view live behind it.
        script: super::script::Script::still(SCREEN_SECS),
        build,
        strings: || TEXT.entries(),
    }
}

/// The title screen.
pub const TITLE: Entry = screen("title", TEXT.title, TEXT.notes_title, 1.0, || {
    Box::new(Title::new())
});
/// Part 1's opener.
pub const PART1: Entry = screen("part1", TEXT.part1, TEXT.notes_part1, 0.5, || {
    Box::new(Section::new(Part::One))
});
/// Part 2's opener.
pub const PART2: Entry = screen("part2", TEXT.part2, TEXT.notes_part2, 0.5, || {
    Box::new(Section::new(Part::Two))
});
/// The conclusion.
pub const CONCLUSION: Entry = screen(
    "conclusion",
    TEXT.conclusion,
    TEXT.notes_conclusion,
    2.0,
    || Box::new(Conclusion),
);
/// The references.
pub const REFERENCES: Entry = screen(
    "references",
    TEXT.references,
    TEXT.notes_references,
    1.0,
    || Box::new(References),
);

/// Size in points of a slide's heading (the stage zoom scales it with the window).
const HEADING_PT: f32 = 40.0;
/// Size in points of a slide's body lines.
const BODY_PT: f32 = 22.0;

/// A line of slide text of `size` points in `colour`, wrapped to the slide.
fn line(ui: &mut egui::Ui, text: &str, size: f32, colour: egui::Color32) {
    ui.add(egui::Label::new(egui::RichText::new(text).size(size).color(colour)).wrap());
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
            Part::One => "part1",
            Part::Two => "part2",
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

/// One row of the suggested-use table: the representation, what to use it for, and the
/// registry ids of the demos that measure it.
struct Use {
    name: Tr,
    use_for: Tr,
    shown_in: &'static [&'static str],
}

/// The talk's suggested use, one row per representation.
const SUGGESTED: [Use; 5] = [
    Use {
        name: TEXT.euler,
        use_for: TEXT.euler_use,
        shown_in: &["quiz", "playground"],
    },
    Use {
        name: TEXT.quaternion,
        use_for: TEXT.quaternion_use,
        shown_in: &["interpolation", "composition", "fk-speed"],
    },
    Use {
        name: TEXT.matrix,
        use_for: TEXT.matrix_use,
        shown_in: &["playground", "fk-speed"],
    },
    Use {
        name: TEXT.axis_angle,
        use_for: TEXT.axis_angle_use,
        shown_in: &["ik"],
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
        let widths = [width * 0.3, width * 0.55, width * 0.15 - small];
        let row = |ui: &mut egui::Ui, cells: [(&str, egui::Color32); 3]| {
            ui.horizontal_top(|ui| {
                for ((text, colour), w) in cells.into_iter().zip(widths) {
                    ui.allocate_ui(egui::vec2(w.max(1.0), 0.0), |ui| {
                        ui.set_width(w.max(1.0));
                        let text = egui::RichText::new(text).size(small).color(colour);
                        ui.add(egui::Label::new(text).wrap());
                    });
                }
            });
        };
        let grey = egui::Color32::GRAY;
        row(
            ui,
            [
                (TEXT.col_representation.get(), grey),
                (TEXT.col_use.get(), grey),
                (TEXT.col_shown.get(), grey),
            ],
        );
        for use_row in &SUGGESTED {
            ui.separator();
            let shown = use_row
                .shown_in
                .iter()
                .filter_map(|id| shared.talk.demo_number(id))
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ");
            row(
                ui,
                [
                    (use_row.name.get(), egui::Color32::WHITE),
                    (use_row.use_for.get(), egui::Color32::LIGHT_GRAY),
                    (&shown, egui::Color32::LIGHT_GRAY),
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

    #[test]
    fn the_sections_list_the_demos_up_to_the_next_screen() {
        let part1 = crate::demos::REGISTRY.index_of("part1").unwrap();
        let part2 = crate::demos::REGISTRY.index_of("part2").unwrap();
        assert_eq!(REGISTRY[part1 + 1].id, "quiz");
        assert!(matches!(REGISTRY[part2 - 1].kind, Kind::Demo { .. }));
        assert_eq!(REGISTRY[part2 + 1].id, "fk-speed");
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
