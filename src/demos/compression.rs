//! `compression`: the talk's statistical processing demo, PCA motion compression, Euler vs
//! expmap vs original. Every frame's joint rotations become one vector in a space (Euler angles
//! in each joint's channel order, raw as files store them (each in ±180°) and unwrapped (the best
//! Euler can do); rotation vectors, unwrapped; or quaternion components), PCA keeps k
//! components, coefficients may be quantised to B bits, and the reconstructions play beside
//! the original: grey original, red raw Euler (what the slide means by Euler), pink unwrapped
//! Euler, blue expmap, green quaternion (optional). Readouts: ratio, ACL-style virtual-vertex
//! error (max, p99) and joint error in cm, the max vertex errors of raw Euler, unwrapped Euler
//! and expmap as headlines, whichever comes out ahead; a rate–distortion plot, bytes against
//! the max vertex error (log–log), of every space by PCA and by kaiten's engine codec
//! ([`crate::codec`], the kind of codec ACL is) encoding the clip at 0.005–1 cm, with ACL 2.1's
//! own result when the clip is one of the three files it was measured on (else ACL's published
//! CMU-wide figure, another method on another scale), and each space's codec bytes at 0.01 cm
//! as readouts.
//!
//! The numbers are [`Pca::compress`] / [`Pca::report`]'s, the calls `kaiten compress` makes,
//! and [`codec::sweep`]'s, the measurement the claims row makes, so window, CLI and claims
//! agree (tested). Fits (four spaces), reconstructions, the PCA sweep and the codec sweep each
//! run on a [`Worker`] thread with a progress line.

use super::demo::{Demo, Entry, Kind, Shared};
use super::lineup::{self, Lineup, PlotStep, WorkingClip, slider_row, space_color};
use super::script::{Act, Script, at};
use crate::anim::compression::{
    ACL_CMU, Compressed, CompressionError, CompressionReport, DEMO_COMPONENTS, Pca,
    sweep_components,
};
use crate::anim::curves::{Space, joint_rotations};
use crate::claims::ids;
use crate::codec::{self, CodecPoint, CodecSpace, measure::COMPARED_PRECISION_CM};
use crate::mocap::Motion;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::{DrawData, Ray};
use crate::text::{Message, Tr};
use crate::ui::fcurves::ShowRecorded;
use crate::ui::palette::egui_color;
use crate::ui::palette::{self, ORIGINAL_GREY};
use crate::ui::placed;
use crate::ui::widgets::{legend_row, swatch};
use crate::ui::worker::Worker;
use crate::ui::{Timeline, Track, TrackComparison};
use egui_plot::{HoverPosition, Line, MarkerShape, Plot, PlotPoints, Points};
use std::sync::Arc;

crate::text::table! {
    /// The `compression` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "PCA compression", "主成分分析 (PCA) による圧縮";
        claim: "The talk: PCA compresses motion better in expmap than in Euler angles; here raw Euler, unwrapped Euler and expmap side by side.",
            "講演の主張: 主成分分析 (PCA) による圧縮は、オイラー角より expmap の方がうまくいく。ここでは生のオイラー角、アンラップしたオイラー角、expmap を並べる。";
        speaker_notes: "Raw Euler, as files store it, is what the slide means: point at its vertex error against expmap's, the raw angles jump where the dancer spins. Then change k and show unwrapped Euler: it comes out ahead at the k the card names.",
            "スライドが言うオイラー角は、ファイルに格納されたままの生の値。その頂点誤差を expmap と比べて示す。ダンサーが回るところで生の角度が跳ぶ。次に k を変え、アンラップしたオイラー角を示す。カードが挙げる k ではこちらが勝つ。";
        heading: "PCA compression", "主成分分析 (PCA) による圧縮";
        k_components: "k components", "主成分の数 k";
        k_hover: "principal components kept; 0 keeps the mean pose only",
            "残す主成分の数。0 なら平均姿勢のみ";
        quantise: "quantise coefficients", "係数を量子化";
        bits: "bits", "ビット数";
        space_euler_raw: "raw Euler", "生のオイラー角";
        space_euler_unwrapped: "unwrapped Euler", "アンラップしたオイラー角";
        space_expmap: "expmap", "expmap";
        space_quat: "quaternion", "クォータニオン";
        detail_euler_raw: "angles in channel order, each in ±180° as files store them", "チャンネル順の角度、ファイルと同じく各 ±180° の範囲";
        detail_euler_unwrapped: "angles in channel order, unwrapped", "チャンネル順の角度、アンラップ";
        detail_expmap: "rotation vectors, unwrapped", "回転ベクトル、アンラップ";
        detail_quat: "components, one hemisphere", "成分、片側の半球";
        legend: "{space}: {detail} (D = {d}){ratio}", "{space}: {detail} (D = {d}){ratio}";
        legend_ratio: ", {ratio}:1", "、{ratio}:1";
        plot_p99: "plot the p99 error, not the max", "最大ではなく p99 の誤差をプロット";
        fitting: "fitting PCA", "PCA を計算中";
        reconstructing: "reconstructing", "再構成中";
        sweeping: "rate–distortion sweep", "圧縮率と誤差の曲線を計算中";
        pca_failed: "{space} PCA: {error}", "{space} の PCA: {error}";
        ratio_note: "Ratio: raw rotations {raw} B (f32) / basis + mean + coefficients. Root translation kept apart, not counted ({translation} B).",
            "圧縮率: 生の回転 {raw} B (f32) / 基底 + 平均 + 係数。ルートの移動は別に保持し、数えない ({translation} B)。";
        errors_note: "Errors in cm ({cm} cm per file unit): virtual vertices {vv} cm along each joint's axes (ACL's metric), and joint positions.",
            "誤差は cm (ファイル単位あたり {cm} cm): 各関節の軸に沿って {vv} cm 離れた仮想頂点 (ACL の指標) と、関節の位置。";
        rd_title: "rate–distortion", "圧縮率と誤差";
        x_axis: "virtual-vertex error, {which} (cm, log)", "仮想頂点の誤差、{which} (cm、対数)";
        x_axis_short: "error, {which} (cm, log)", "誤差、{which} (cm、対数)";
        which_max: "max", "最大";
        which_p99: "p99", "p99";
        y_axis: "bytes (log)", "バイト数 (対数)";
        acl_name: "ACL 2.0 (another method)", "ACL 2.0 (別の手法)";
        acl_note: "◆ ACL on all of CMU, {ratio}:1: another method, another scale",
            "◆ CMU 全体での ACL、{ratio}:1: 別の手法、別の規模";
        acl_measured_name: "ACL 2.1, measured on this file", "ACL 2.1、このファイルで測定";
        acl_measured_note: "◆ ACL 2.1, measured on this file: {bytes} B at {cm} cm",
            "◆ ACL 2.1、このファイルで測定: {cm} cm で {bytes} B";
        pca_curve: "PCA: {space}", "PCA: {space}";
        codec_curve: "codec: {space}, {bytes} B at {cm} cm", "コーデック: {space}、{cm} cm で {bytes} B";
        codec_curve_short: "codec: {space}", "コーデック: {space}";
        codec_encoding: "codec: encoding at 0.005–1 cm", "コーデック: 0.005–1 cm で符号化中";
        codec_failed: "codec: {error}", "コーデック: {error}";
        bytes_note: "Plot: bytes stored against the max vertex error. PCA: basis + mean + coefficients + the root translation as f32. Codec (dashed, squares): kaiten's engine codec, the kind ACL is, its whole stream at 0.005–1 cm asked.",
            "グラフ: 格納するバイト数と頂点誤差の最大。PCA: 基底 + 平均 + 係数 + f32 のルートの移動。コーデック (破線、四角): kaiten のエンジン用コーデック (ACL と同じ種類)、要求精度 0.005–1 cm でのストリーム全体。";
        codec_bytes: "codec {name}: bytes at {cm} cm", "コーデック {name}: {cm} cm でのバイト数";
        codec_max: "codec {name}: max error at {cm} cm", "コーデック {name}: {cm} cm での最大誤差";
        track: "{space} k = {k}", "{space} k = {k}";
        ratio: "{name}: ratio", "{name}: 圧縮率";
        vertex_max: "{name}: vertex max", "{name}: 頂点の最大誤差";
        vertex_p99: "{name}: vertex p99", "{name}: 頂点の p99 誤差";
        joint_max: "{name}: joint max", "{name}: 関節の最大誤差";
    }
}

/// The compression demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "compression",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::PCA_EXPMAP_VS_EULER, ids::CODEC_EXPMAP_VS_EULER],
    clip: Builtin::Dance,
    keys: &[lineup::NEXT_PLOT],
    script: SCRIPT,
    build: || Box::new(CompressionDemo::new()),
    strings: || TEXT.entries(),
};
/// The performance: k swept from 1 to 24 components.
const SCRIPT: Script = Script {
    secs: 15.0,
    steps: &[at(
        1.0,
        Act::Sweep {
            control: "k",
            from: 1.0,
            to: 24.0,
            secs: 11.5,
        },
    )],
};

/// The compression spaces, in slot order after the original: raw Euler (what the slide means by
/// Euler, as files store it), unwrapped Euler (the best Euler can do), expmap, quaternion.
pub const SPACES: [Space; 4] = [
    Space::Euler,
    Space::EulerUnwrapped,
    Space::Expmap,
    Space::Quat,
];

/// What the presenter sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CompressionSettings {
    /// Principal components kept (0: the mean pose).
    pub components: usize,
    /// Bits per coefficient, `None` for f32.
    pub bits: Option<u32>,
    /// Also show the quaternion-components reconstruction (a fourth, green skeleton).
    pub quat: bool,
}

impl Default for CompressionSettings {
    fn default() -> Self {
        Self {
            components: DEMO_COMPONENTS,
            bits: None,
            quat: false,
        }
    }
}

impl CompressionSettings {
    /// The spaces on show: raw Euler, unwrapped Euler, expmap, (quat).
    pub fn spaces(&self) -> &'static [Space] {
        if self.quat { &SPACES } else { &SPACES[..3] }
    }
}

/// The clip a fit belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FitKey {
    generation: u64,
    cm_per_unit: f64,
}

/// The fits of one clip, one per space of [`SPACES`].
struct Fits {
    key: FitKey,
    pcas: Result<Vec<Arc<Pca>>, Message>,
}

/// Reconstructions at one setting.
struct Reconstructions {
    key: FitKey,
    settings: CompressionSettings,
    results: Result<Vec<Compressed>, CompressionError>,
}

/// The rate–distortion curves at one bit width.
struct Sweep {
    key: FitKey,
    bits: Option<u32>,
    curves: Result<Vec<Vec<CompressionReport>>, CompressionError>,
}

/// The codec's rate–distortion curves of one clip, one per space of [`CodecSpace::ALL`].
struct CodecCurves {
    key: FitKey,
    curves: Result<Vec<Vec<CodecPoint>>, Message>,
}

/// The PCA space whose colour and name a codec space takes: the same coordinates.
fn pca_space(space: CodecSpace) -> Space {
    match space {
        CodecSpace::Expmap => Space::Expmap,
        CodecSpace::Quat => Space::Quat,
        CodecSpace::Euler => Space::EulerUnwrapped,
        CodecSpace::EulerRaw => Space::Euler,
    }
}

/// The compression demo.
pub struct CompressionDemo {
    source: WorkingClip,
    settings: CompressionSettings,
    fits: Option<Fits>,
    fit_requested: Option<FitKey>,
    fit_worker: Worker<Fits>,
    shown: Option<Reconstructions>,
    shown_count: u64,
    recon_requested: Option<(FitKey, CompressionSettings)>,
    recon_worker: Worker<Reconstructions>,
    sweep: Option<Sweep>,
    sweep_requested: Option<(FitKey, Option<u32>)>,
    sweep_worker: Worker<Sweep>,
    codec: Option<CodecCurves>,
    codec_requested: Option<FitKey>,
    codec_worker: Worker<CodecCurves>,
    /// Plot the p99 instead of the max vertex error.
    plot_p99: bool,
    lineup: Lineup,
    curves: TrackComparison,
    plot: PlotStep,
}

impl Default for CompressionDemo {
    fn default() -> Self {
        Self::new()
    }
}

/// Name of a compression space in the legend and readouts, in the current language.
fn space_label(space: Space) -> &'static str {
    space_name(space).get()
}

/// The space's name in both languages (a worker's message is shown in the UI's language).
fn space_name(space: Space) -> Tr {
    match space {
        Space::Euler => TEXT.space_euler_raw,
        Space::EulerUnwrapped => TEXT.space_euler_unwrapped,
        Space::Expmap => TEXT.space_expmap,
        Space::Quat => TEXT.space_quat,
    }
}

/// What the space's frame vector holds.
fn space_detail(space: Space) -> &'static str {
    match space {
        Space::Euler => TEXT.detail_euler_raw,
        Space::EulerUnwrapped => TEXT.detail_euler_unwrapped,
        Space::Expmap => TEXT.detail_expmap,
        Space::Quat => TEXT.detail_quat,
    }
    .get()
}

/// The reconstruction of `space` in `shown`, if it holds one.
fn result_of(shown: Option<&Reconstructions>, space: Space) -> Option<&Compressed> {
    shown?
        .results
        .as_ref()
        .ok()?
        .iter()
        .find(|c| c.report.space == space)
}

/// Errors below this are drawn at it on the log axis (FK in f32 rounds at about 1e-4 cm; a
/// full-rank reconstruction is that exact).
const PLOT_FLOOR_CM: f64 = 1e-3;

impl CompressionDemo {
    /// The demo on the built-in dance with the default settings; nothing is computed until it
    /// is first updated.
    pub fn new() -> Self {
        let source = WorkingClip::builtin();
        Self {
            lineup: Lineup::new(&source.motion),
            source,
            settings: CompressionSettings::default(),
            fits: None,
            fit_requested: None,
            fit_worker: Worker::default(),
            shown: None,
            shown_count: 0,
            recon_requested: None,
            recon_worker: Worker::default(),
            sweep: None,
            sweep_requested: None,
            sweep_worker: Worker::default(),
            codec: None,
            codec_requested: None,
            codec_worker: Worker::default(),
            plot_p99: false,
            curves: TrackComparison::new(true),
            plot: PlotStep::default(),
        }
    }

    /// The settings (the sliders); a change is computed at the next update.
    pub fn settings_mut(&mut self) -> &mut CompressionSettings {
        &mut self.settings
    }

    /// The report of `space` on show, if it was computed for the current settings.
    pub fn report(&self, space: Space) -> Option<CompressionReport> {
        let shown = self
            .shown
            .as_ref()
            .filter(|r| r.key == self.fit_key() && r.settings == self.settings)?;
        shown
            .results
            .as_ref()
            .ok()?
            .iter()
            .find(|c| c.report.space == space)
            .map(|c| c.report)
    }

    /// The rate–distortion curve of `space` on show, if swept at the current bit width.
    pub fn sweep(&self, space: Space) -> Option<&[CompressionReport]> {
        let sweep = self
            .sweep
            .as_ref()
            .filter(|s| s.key == self.fit_key() && s.bits == self.settings.bits)?;
        let curves = sweep.curves.as_ref().ok()?;
        curves
            .iter()
            .find(|c| c.first().is_some_and(|r| r.space == space))
            .map(Vec::as_slice)
    }

    /// The codec's curve of `space` on show (bytes and measured error at each precision of
    /// [`codec::measure::SWEEP_PRECISIONS_CM`]), if encoded for the current clip.
    pub fn codec_curve(&self, space: CodecSpace) -> Option<&[CodecPoint]> {
        let curves = self
            .codec
            .as_ref()
            .filter(|c| c.key == self.fit_key())?
            .curves
            .as_ref()
            .ok()?;
        curves
            .iter()
            .find(|c| c.first().is_some_and(|p| p.space == space))
            .map(Vec::as_slice)
    }

    /// The codec's point of `space` at the compared precision (0.01 cm), if encoded.
    fn codec_at_compared(&self, space: CodecSpace) -> Option<CodecPoint> {
        self.codec_curve(space)?
            .iter()
            .find(|p| p.precision_cm == COMPARED_PRECISION_CM)
            .copied()
    }

    /// ACL 2.1's measured figure when the clip on show is one of the files it was measured on
    /// (same file name, frame count and unit).
    fn acl_measured(&self) -> Option<&'static codec::AclFigure> {
        let name = self.source.name.as_deref()?;
        let file = std::path::Path::new(name).file_name()?.to_str()?;
        let clip = &self.source.motion.clip;
        codec::acl_figure(file).filter(|a| {
            a.frames == clip.frame_count()
                && a.joints == clip.joint_count()
                && (a.cm_per_unit - self.source.cm_per_unit).abs() < 1e-3
        })
    }

    fn fit_key(&self) -> FitKey {
        FitKey {
            generation: self.source.generation,
            cm_per_unit: self.source.cm_per_unit,
        }
    }

    /// The fits of the current clip, if done.
    fn pcas(&self) -> Option<&Vec<Arc<Pca>>> {
        self.fits
            .as_ref()
            .filter(|f| f.key == self.fit_key())
            .and_then(|f| f.pcas.as_ref().ok())
    }

    /// Collects finished jobs and asks for what the settings need: fits of the clip, then the
    /// reconstructions at k and B, and the sweep at B.
    fn compute(&mut self) {
        let key = self.fit_key();
        if let Some(fits) = self.fit_worker.poll() {
            self.fits = Some(fits);
        }
        if let Some(r) = self.recon_worker.poll()
            && r.key.generation == key.generation
        {
            self.shown = Some(r);
            self.shown_count += 1;
        }
        if let Some(s) = self.sweep_worker.poll() {
            self.sweep = Some(s);
        }
        if let Some(c) = self.codec_worker.poll() {
            self.codec = Some(c);
        }
        if self.codec_requested != Some(key) {
            self.codec_requested = Some(key);
            let motion = self.source.motion.clone();
            self.codec_worker
                .request(TEXT.codec_encoding.get(), move |progress| {
                    let precisions = codec::measure::SWEEP_PRECISIONS_CM;
                    progress.set_total(CodecSpace::ALL.len() * precisions.len());
                    let (skeleton, clip) = (&motion.skeleton, &motion.clip);
                    let raw = crate::anim::measure::Posed::new(skeleton, clip);
                    let curves = CodecSpace::ALL
                        .iter()
                        .map(|&space| {
                            codec::sweep(
                                skeleton,
                                clip,
                                &raw,
                                space,
                                key.cm_per_unit,
                                &precisions,
                                || progress.step(),
                            )
                        })
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(|e| TEXT.codec_failed.msg().with("error", e.to_string()));
                    CodecCurves { key, curves }
                });
        }
        if self.fit_requested != Some(key) {
            self.fit_requested = Some(key);
            let motion = self.source.motion.clone();
            self.fit_worker
                .request(TEXT.fitting.get(), move |progress| {
                    progress.set_total(SPACES.len());
                    let pcas = SPACES
                        .iter()
                        .map(|&space| {
                            let pca =
                                Pca::fit(&motion.skeleton, &motion.clip, space, key.cm_per_unit)
                                    .map(Arc::new)
                                    .map_err(|e| {
                                        TEXT.pca_failed
                                            .msg()
                                            .with_msg("space", space_name(space).msg())
                                            .with_msg("error", e.message())
                                    });
                            progress.step();
                            pca
                        })
                        .collect();
                    Fits { key, pcas }
                });
        }
        let Some(pcas) = self.pcas().cloned() else {
            return;
        };
        let settings = self.settings;
        if self.recon_requested != Some((key, settings)) {
            self.recon_requested = Some((key, settings));
            let pcas = pcas.clone();
            self.recon_worker
                .request(TEXT.reconstructing.get(), move |progress| {
                    let chosen: Vec<&Arc<Pca>> = pcas
                        .iter()
                        .filter(|p| settings.spaces().contains(&p.space()))
                        .collect();
                    progress.set_total(chosen.len());
                    let results = chosen
                        .into_iter()
                        .map(|p| {
                            let c = p.compress(settings.components, settings.bits);
                            progress.step();
                            c
                        })
                        .collect();
                    Reconstructions {
                        key,
                        settings,
                        results,
                    }
                });
        }
        if self.sweep_requested != Some((key, settings.bits)) {
            self.sweep_requested = Some((key, settings.bits));
            let bits = settings.bits;
            self.sweep_worker
                .request(TEXT.sweeping.get(), move |progress| {
                    let ks: Vec<Vec<usize>> =
                        pcas.iter().map(|p| sweep_components(p.dims())).collect();
                    progress.set_total(ks.iter().map(Vec::len).sum());
                    let curves = pcas
                        .iter()
                        .zip(&ks)
                        .map(|(p, ks)| {
                            ks.iter()
                                .map(|&k| {
                                    let r = p.report(k, bits);
                                    progress.step();
                                    r
                                })
                                .collect::<Result<Vec<_>, _>>()
                        })
                        .collect();
                    Sweep { key, bits, curves }
                });
        }
    }

    /// The reconstruction of `space` on show (of the current clip, perhaps older settings).
    fn shown_result(&self, space: Space) -> Option<&Compressed> {
        result_of(self.shown.as_ref(), space)
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let max_k = self
            .pcas()
            .and_then(|p| p.iter().map(|p| p.dims()).min())
            .unwrap_or(3 * self.source.motion.skeleton.joint_count());
        let s = &mut self.settings;
        s.components = s.components.min(max_k);
        slider_row(ui, TEXT.k_components.get(), 48.0, |ui| {
            ui.add(
                egui::Slider::new(&mut s.components, 0..=max_k)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .clamping(egui::SliderClamping::Always),
            )
            .on_hover_text(TEXT.k_hover.get())
        });
        let mut quantise = s.bits.is_some();
        ui.checkbox(&mut quantise, TEXT.quantise.get());
        let mut bits = s.bits.unwrap_or(12);
        slider_row(ui, TEXT.bits.get(), 48.0, |ui| {
            ui.add_enabled(
                quantise,
                egui::Slider::new(&mut bits, 1..=24).custom_formatter(crate::ui::widgets::typeset),
            )
        });
        s.bits = quantise.then_some(bits);
    }

    /// The legend: what each skeleton is, with its ratio; the quaternion one can be switched on.
    fn legend_ui(&mut self, ui: &mut egui::Ui) {
        legend_row(ui, ORIGINAL_GREY, lineup::TEXT.original.get());
        let joints = self.source.motion.skeleton.joint_count();
        for space in SPACES {
            let ratio = self
                .shown_result(space)
                .filter(|_| self.settings.spaces().contains(&space))
                .map_or(String::new(), |c| {
                    TEXT.legend_ratio
                        .fill(&[("ratio", &crate::readout::format_number(c.report.ratio))])
                });
            let text = TEXT.legend.fill(&[
                ("space", &space_label(space)),
                ("detail", &space_detail(space)),
                ("d", &(space.dims() * joints)),
                ("ratio", &ratio),
            ]);
            if space == Space::Quat {
                ui.horizontal_wrapped(|ui| {
                    swatch(ui, space_color(space));
                    ui.checkbox(&mut self.settings.quat, text);
                });
            } else {
                legend_row(ui, space_color(space), text);
            }
        }
    }

    /// The rate–distortion plot: bytes stored against the vertex error, log–log; every space by
    /// PCA (k swept, the current k marked) and by the codec (precisions swept, dashed, squares),
    /// and ACL as a labelled point: its own result on this file when it is one of the three it
    /// was measured on, else its CMU-wide ratio applied to this clip (another method, another
    /// scale). The legend sits in the lower left, where no curve goes (few bytes and a small
    /// error at once is what no method reaches), and only where it leaves the curves room.
    fn plot_ui(&self, ui: &mut egui::Ui) {
        let p99 = self.plot_p99;
        let log_error = |e: f64| e.max(PLOT_FLOOR_CM).log10();
        let error = |r: &CompressionReport| {
            log_error(if p99 {
                r.vertex_error.p99_cm
            } else {
                r.vertex_error.max_cm
            })
        };
        let codec_error =
            |p: &CodecPoint| log_error(if p99 { p.p99_error_cm } else { p.max_error_cm });
        // PCA's bytes are what it stores: the rotations' basis, mean and coefficients, and the
        // root translation it keeps as f32 (the codec's stream holds the translation too).
        let pca_bytes =
            |r: &CompressionReport| ((r.compressed_bytes + r.translation_bytes) as f64).log10();
        // Grid lines at every decade (and at 2 and 5 where fewer than two decades show),
        // labelled with the plain number.
        let decades = |input: egui_plot::GridInput| {
            crate::ui::axes::log_marks(input.bounds.0, input.bounds.1)
        };
        let decade = crate::ui::axes::log_label;
        let which = if p99 { TEXT.which_p99 } else { TEXT.which_max }.get();
        let title = TEXT.rd_title.get();
        let cell = crate::ui::fcurves::plot_cell(ui, 1, 1);
        let cm = crate::readout::format_number(COMPARED_PRECISION_CM);
        let acl_color = palette::REFERENCE_GOLD;
        let (acl, acl_name, acl_note) = match self.acl_measured() {
            Some(a) => (
                [
                    log_error(if p99 { a.p99_error_cm } else { a.max_error_cm }),
                    (a.compressed_bytes as f64).log10(),
                ],
                TEXT.acl_measured_name.get(),
                TEXT.acl_measured_note.fill(&[
                    ("bytes", &a.compressed_bytes),
                    (
                        "cm",
                        &crate::readout::format_number(if p99 {
                            a.p99_error_cm
                        } else {
                            a.max_error_cm
                        }),
                    ),
                ]),
            ),
            None => {
                let clip = &self.source.motion.clip;
                let raw = codec::acl_raw_bytes(clip.frame_count(), clip.joint_count());
                (
                    [
                        log_error(if p99 {
                            ACL_CMU.p99_error_cm
                        } else {
                            ACL_CMU.max_error_cm
                        }),
                        (raw as f64 / ACL_CMU.ratio).log10(),
                    ],
                    TEXT.acl_name.get(),
                    TEXT.acl_note
                        .fill(&[("ratio", &crate::readout::format_number(ACL_CMU.ratio))]),
                )
            }
        };
        placed::scope(ui, "plot: rate-distortion", |ui| {
            ui.set_width(cell.x);
            let extra = crate::ui::fcurves::caption(ui, title);
            // ACL's note goes under the plot, outside the curves: the plot gives up the rows it
            // wraps to.
            let row = ui.text_style_height(&egui::TextStyle::Body);
            let note = crate::ui::wrap::height(ui, acl_note.as_str(), cell.x)
                + ui.spacing().item_spacing.y;
            let plot = Plot::new("rate-distortion")
                .width(cell.x)
                .height(crate::ui::fcurves::plot_height(ui, cell.y - extra - note))
                .min_size(egui::Vec2::splat(16.0))
                .allow_scroll(false)
                .x_grid_spacer(decades)
                .y_grid_spacer(crate::ui::axes::clear_of_ends(decades, row))
                .custom_x_axes(vec![
                    egui_plot::AxisHints::new_x()
                        // A narrow plot gets the short label: the long one ran past its sides.
                        .label(
                            if cell.x >= 300.0 {
                                TEXT.x_axis
                            } else {
                                TEXT.x_axis_short
                            }
                            .fill(&[("which", &which)]),
                        )
                        .formatter(decade)
                        .label_spacing(28.0..=40.0),
                ])
                .y_axis_formatter(decade)
                .label_formatter(|hover| match hover {
                    HoverPosition::NearDataPoint {
                        plot_name,
                        position,
                        ..
                    } => Some(format!(
                        "{plot_name}\n{} cm, {} B",
                        crate::readout::format_number(10f64.powf(position.x)),
                        crate::readout::format_number(10f64.powf(position.y).round())
                    )),
                    HoverPosition::Elsewhere { .. } => None,
                });
            // The y axis's title only where it fits beside the curves: a plot a few lines tall
            // (1024x768 at UI scale 2) has no room for it. The caption names both axes;
            // hovering ACL's diamond names it.
            let roomy = cell.y >= 10.0 * ui.text_style_height(&egui::TextStyle::Body);
            let plot = if roomy {
                plot.y_axis_label(TEXT.y_axis.get())
            } else {
                plot
            };
            plot.show_as(ui, "rate-distortion", title, |plot| {
                for &space in &SPACES {
                    let Some(curve) = self.sweep(space) else {
                        continue;
                    };
                    let color = egui_color(space_color(space));
                    let name = TEXT.pca_curve.fill(&[("space", &space_label(space))]);
                    let points: Vec<[f64; 2]> =
                        curve.iter().map(|r| [error(r), pca_bytes(r)]).collect();
                    plot.line(
                        Line::new(name.as_str(), PlotPoints::from(points.clone()))
                            .color(color)
                            .width(1.5),
                    );
                    plot.points(
                        Points::new(name.as_str(), PlotPoints::from(points))
                            .color(color)
                            .radius(2.5),
                    );
                    if let Some(r) = self.report(space) {
                        plot.points(
                            Points::new(
                                name.as_str(),
                                PlotPoints::from([error(&r), pca_bytes(&r)]),
                            )
                            .shape(MarkerShape::Circle)
                            .filled(false)
                            .color(color)
                            .radius(7.0),
                        );
                    }
                }
                for space in CodecSpace::ALL {
                    let Some(curve) = self.codec_curve(space) else {
                        continue;
                    };
                    let label = space_label(pca_space(space));
                    // Named on hover (there is no legend over the curves): with its bytes at
                    // the compared precision once that point is in.
                    let name = match self.codec_at_compared(space) {
                        Some(p) => TEXT.codec_curve.fill(&[
                            ("space", &label),
                            ("bytes", &p.bytes),
                            ("cm", &cm),
                        ]),
                        None => TEXT.codec_curve_short.fill(&[("space", &label)]),
                    };
                    let color = egui_color(space_color(pca_space(space)));
                    let points: Vec<[f64; 2]> = curve
                        .iter()
                        .map(|p| [codec_error(p), (p.bytes as f64).log10()])
                        .collect();
                    plot.line(
                        Line::new(name.as_str(), PlotPoints::from(points.clone()))
                            .color(color)
                            .width(2.0)
                            .style(egui_plot::LineStyle::dashed_loose()),
                    );
                    plot.points(
                        Points::new(name.as_str(), PlotPoints::from(points))
                            .shape(MarkerShape::Square)
                            .color(color)
                            .radius(3.5),
                    );
                }
                plot.points(
                    Points::new(acl_name, PlotPoints::from(acl))
                        .shape(MarkerShape::Diamond)
                        .color(acl_color)
                        .radius(6.0),
                );
            });
            crate::ui::wrap::colored(ui, acl_color, acl_note);
        });
    }
}

impl Demo for CompressionDemo {
    fn update(&mut self, dt_secs: f32) {
        self.compute();
        self.pose(dt_secs);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        if self.source.ui(ui) {
            self.on_new_clip();
        }
        ui.separator();
        self.controls_ui(ui);
        ui.separator();
        self.legend_ui(ui);
        self.lineup.ui(ui, &self.source.motion.skeleton);
        ui.checkbox(&mut self.plot_p99, TEXT.plot_p99.get());
        self.fit_worker.status_ui(ui);
        self.recon_worker.status_ui(ui);
        self.sweep_worker.status_ui(ui);
        self.codec_worker.status_ui(ui);
        if let Some(Err(e)) = self.fits.as_ref().map(|f| &f.pcas) {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, e.get());
        }
        if let Some(Err(e)) = self.codec.as_ref().map(|c| &c.curves) {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, e.get());
        }
        let raw = self.shown_result(Space::Expmap).map(|c| c.report);
        if let Some(r) = raw {
            crate::ui::wrap::small(
                ui,
                TEXT.ratio_note
                    .fill(&[("raw", &r.raw_bytes), ("translation", &r.translation_bytes)]),
            );
        }
        crate::ui::wrap::small(
            ui,
            TEXT.errors_note.fill(&[
                (
                    "cm",
                    &crate::readout::format_number(self.source.cm_per_unit),
                ),
                ("vv", &crate::anim::measure::VIRTUAL_VERTEX_CM),
            ]),
        );
        crate::ui::wrap::small(ui, TEXT.bytes_note.get());
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        // On stage one plot at a time: the rate–distortion plot, then each F-curve.
        let n = 1 + TrackComparison::count(shared.representation);
        if let Some(i) = self.plot.shown(ui, shared, n) {
            crate::ui::placed::vertical_scroll(ui, "compression bottom", |ui| match i {
                0 => self.plot_ui(ui),
                _ => self.curves_ui(ui, shared, Some(i - 1)),
            });
            return;
        }
        // Two columns, the rate–distortion plot and the F-curves, each filling its height and
        // scrolling where a small window leaves less than its least size; one column, the
        // plot over the curves, where two would be too narrow to read (ten rows of text).
        let spacing = ui.spacing().item_spacing.x;
        let width = (ui.available_width() - spacing) / 2.0;
        let height = ui.available_height();
        if width < 10.0 * ui.text_style_height(&egui::TextStyle::Body) {
            crate::ui::placed::vertical_scroll(ui, "compression bottom", |ui| {
                self.plot_ui(ui);
                self.curves_ui(ui, shared, None);
            });
            return;
        }
        let column = egui::Layout::top_down(egui::Align::Min);
        ui.horizontal_top(|ui| {
            ui.allocate_ui_with_layout(egui::vec2(width, height), column, |ui| {
                crate::ui::placed::vertical_scroll(ui, "compression plot", |ui| self.plot_ui(ui));
            });
            ui.allocate_ui_with_layout(egui::vec2(width, height), column, |ui| {
                crate::ui::placed::vertical_scroll(ui, "compression curves", |ui| {
                    self.curves_ui(ui, shared, None)
                });
            });
        });
    }

    /// On stage the rate–distortion plot, what the headline errors are read against, shows
    /// large.
    fn large_bottom(&self, shared: &Shared) -> bool {
        shared.stage
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        self.lineup.draw(draw);
    }

    fn readouts(&self) -> Vec<Readout> {
        let mut out = Vec::new();
        for &space in self.settings.spaces() {
            let Some(c) = self.shown_result(space) else {
                continue;
            };
            let r = &c.report;
            let name = space_label(space);
            let id = space.name();
            out.push(Readout::quantity(
                format!("{id}-ratio"),
                TEXT.ratio.fill(&[("name", &name)]),
                r.ratio,
                ": 1",
            ));
            let vertex_max = Readout::quantity(
                format!("{id}-vertex-max"),
                TEXT.vertex_max.fill(&[("name", &name)]),
                r.vertex_error.max_cm,
                "cm",
            );
            // The slide's figures: how far raw Euler, unwrapped Euler and expmap
            // reconstructions are off at the same ratio (the quaternion one is optional).
            out.push(if space == Space::Quat {
                vertex_max
            } else {
                vertex_max.headline(space_color(space))
            });
            out.push(Readout::quantity(
                format!("{id}-vertex-p99"),
                TEXT.vertex_p99.fill(&[("name", &name)]),
                r.vertex_error.p99_cm,
                "cm",
            ));
            out.push(Readout::quantity(
                format!("{id}-joint-max"),
                TEXT.joint_max.fill(&[("name", &name)]),
                r.joint_error.max_cm,
                "cm",
            ));
        }
        // The codec's bytes at 0.01 cm per space, and the error it measured there.
        let cm = crate::readout::format_number(COMPARED_PRECISION_CM);
        for space in CodecSpace::ALL {
            let Some(p) = self.codec_at_compared(space) else {
                continue;
            };
            let name = space_label(pca_space(space));
            let id = space.name();
            out.push(Readout::count(
                format!("codec-{id}-bytes"),
                TEXT.codec_bytes.fill(&[("name", &name), ("cm", &cm)]),
                p.bytes,
            ));
            out.push(Readout::quantity(
                format!("codec-{id}-max"),
                TEXT.codec_max.fill(&[("name", &name), ("cm", &cm)]),
                p.max_error_cm,
                "cm",
            ));
        }
        // Headlines first (a stable sort keeps the rest in their order).
        out.sort_by_key(|r| r.headline.is_none());
        out
    }

    fn key(&mut self, key: egui::Key) -> bool {
        if key != egui::Key::P {
            return false;
        }
        self.plot.step();
        true
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.lineup.timeline)
    }

    fn cancel(&mut self) {
        self.fit_worker.cancel();
        self.recon_worker.cancel();
        self.sweep_worker.cancel();
        self.codec_worker.cancel();
    }

    fn stopping(&self) -> bool {
        self.fit_worker.stopping()
            || self.recon_worker.stopping()
            || self.sweep_worker.stopping()
            || self.codec_worker.stopping()
    }

    fn busy(&self) -> bool {
        self.fit_worker.busy()
            || self.recon_worker.busy()
            || self.sweep_worker.busy()
            || self.codec_worker.busy()
    }

    fn extent(&self) -> Option<(glam::Vec3, f32)> {
        self.lineup.extent()
    }

    fn across(&self) -> f32 {
        self.lineup.across()
    }

    fn follow(&self) -> Option<glam::Vec3> {
        self.lineup.follow()
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        self.lineup.select_at(ray);
        false
    }

    fn open_motion(&mut self, motion: &Motion, name: &str) -> bool {
        self.source.replace(motion, name);
        self.on_new_clip();
        true
    }

    fn set_control(&mut self, id: &str, value: f64) -> bool {
        if id != "k" {
            return false;
        }
        self.settings.components = value.round().max(0.0) as usize;
        true
    }
}

impl CompressionDemo {
    /// After the clip changed: new line-up and timeline, results dropped, the original posed
    /// (and the others as ghosts of it). Nothing is fitted here: a motion is opened on every
    /// demo, and the fits start at the next [`Demo::update`], which only the demo on show gets.
    /// (A new unit only refits: the fits' key holds it.)
    fn on_new_clip(&mut self) {
        self.lineup.reset(&self.source.motion);
        self.shown = None;
        self.pose(0.0);
    }

    /// Advances playback and poses the line-up: the original and each reconstruction on show.
    fn pose(&mut self, dt_secs: f32) {
        let skeleton = &self.source.motion.skeleton;
        let original = &self.source.motion.clip;
        let mut clips = vec![(Some(original), ORIGINAL_GREY)];
        clips.extend(self.settings.spaces().iter().map(|&space| {
            (
                result_of(self.shown.as_ref(), space).map(|c| &c.clip),
                space_color(space),
            )
        }));
        self.lineup
            .advance_and_pose(dt_secs, skeleton, &clips, original);
    }

    /// F-curves of the chosen joint: original and each reconstruction (only plot `only` of them,
    /// as [`TrackComparison::ui`]).
    fn curves_ui(&mut self, ui: &mut egui::Ui, shared: &Shared, only: Option<usize>) {
        let skeleton = &self.source.motion.skeleton;
        let j = self.lineup.joint(skeleton);
        let title = lineup::TEXT
            .local_rotation
            .fill(&[("joint", &skeleton.joints[j].name)]);
        let convention = skeleton.joint_convention(j);
        let key = (self.shown_count << 1 | u64::from(self.settings.quat)) << 16 | j as u64;
        let (source, shown, spaces) = (&self.source, &self.shown, self.settings.spaces());
        let tracks = || {
            let mut tracks = vec![Track {
                label: lineup::TEXT.original.get().into(),
                color: egui_color(ORIGINAL_GREY),
                rotations: joint_rotations(&source.motion.clip, j),
            }];
            let results = shown.iter().flat_map(|s| s.results.iter().flatten());
            for c in results.filter(|c| spaces.contains(&c.report.space)) {
                tracks.push(Track {
                    label: TEXT.track.fill(&[
                        ("space", &space_label(c.report.space)),
                        ("k", &c.report.components),
                    ]),
                    color: egui_color(space_color(c.report.space)),
                    rotations: joint_rotations(&c.clip, j),
                });
            }
            tracks
        };
        self.curves.ui(
            ui,
            &title,
            shared.representation,
            convention,
            key,
            f64::from(source.motion.clip.frame_time_secs()),
            tracks,
            f64::from(self.lineup.timeline.time_secs),
            only,
        );
    }
}
