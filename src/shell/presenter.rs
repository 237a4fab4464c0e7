//! The presenter's window (`kaiten --presenter`, `kaiten shot --view presenter`): for the
//! laptop screen while the audience window is on the projector. It shows the current screen
//! (the audience window's picture and its headline figures), the next one, the current entry's speaker notes,
//! a clock, the elapsed time and a pacing timer against the talk's plan
//! ([`crate::demos::Entry::minutes`]), and it takes the same keys as the audience window.
//!
//! It has an egui context and renderer of its own and reads the [`Viewer`]; the audience
//! window's frame runs first, into an offscreen texture ([`Offscreen`]) that this window shows
//! scaled and the audience window's surface gets a copy of, so the picture is the one the
//! audience sees: slides, panels, title cards and all.

use super::viewer::{FrameInput, Viewer, as_if_filled, panel_colour, unfilled};
use crate::demos::REGISTRY;
use crate::painter::UiRenderer;
use crate::render::Gpu;
use crate::render::offscreen::Offscreen;
use crate::ui::palette::{HANDLE_GREEN, egui_color};

crate::text::table! {
    /// The presenter window's strings (crate::text).
    pub TEXT: Strings {
        window_title: "kaiten: presenter", "kaiten: 発表者";
        now: "Now", "現在";
        next: "Next", "次";
        end: "(end of the talk)", "(講演の終わり)";
        notes: "Notes", "ノート";
        clock: "clock", "時計";
        elapsed: "elapsed {elapsed} of {planned}", "経過 {elapsed} / 予定 {planned}";
        on_screen: "on this screen {secs} of {planned}", "この画面 {secs} / 予定 {planned}";
        ahead: "{by} ahead", "{by} 早い";
        behind: "{by} behind", "{by} 遅れ";
        on_time: "on time", "予定どおり";
        not_started: "the clock starts when you leave the title", "タイトルを離れると計時を開始";
        blackout: "BLACKOUT: the audience sees black (.)", "ブラックアウト中: 聴衆には黒い画面 (.)";
        card: "title card on show", "タイトルカード表示中";
    }
}

/// Minutes and seconds, "12:05".
fn mm_ss(secs: f64) -> String {
    let secs = secs.max(0.0).round() as u64;
    format!("{}:{:02}", secs / 60, secs % 60)
}

/// How far the talk is from its plan: where the clock stands against the planned start and end
/// of the current entry ([`crate::demos::Entry::minutes`], summed in the talk's order from the
/// entry after the title, when the clock starts).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pace {
    /// The clock has not started (still on the title).
    NotStarted,
    /// Earlier than the planned start of this screen, by so many seconds.
    Ahead(f64),
    /// Within this screen's planned time.
    OnTime,
    /// Later than the planned end of this screen, by so many seconds.
    Behind(f64),
}

/// The pace at `talk_secs` into the talk on entry `current`.
pub fn pace(current: usize, talk_secs: Option<f64>) -> Pace {
    let Some(t) = talk_secs else {
        return Pace::NotStarted;
    };
    let planned_start = planned_until(current);
    let planned_end = planned_until(current + 1);
    if t < planned_start {
        Pace::Ahead(planned_start - t)
    } else if t > planned_end {
        Pace::Behind(t - planned_end)
    } else {
        Pace::OnTime
    }
}

/// The whole talk's planned length in seconds, from leaving the title.
pub fn planned_secs() -> f64 {
    planned_until(REGISTRY.len())
}

/// The planned seconds of the entries before `end`, less the title's: the clock starts when
/// the talk leaves the title, so the plan counts from there too (exactly on plan read
/// "1:00 ahead" when it counted the title's minute).
fn planned_until(end: usize) -> f64 {
    REGISTRY[1.min(end)..end.min(REGISTRY.len())]
        .iter()
        .map(|e| f64::from(e.minutes) * 60.0)
        .sum()
}

/// A window's or a monitor's rectangle on the desktop, in physical pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PxRect {
    /// The left edge.
    pub x: i32,
    /// The top edge.
    pub y: i32,
    /// The width.
    pub w: u32,
    /// The height.
    pub h: u32,
}

impl PxRect {
    fn right(self) -> i64 {
        i64::from(self.x) + i64::from(self.w)
    }

    fn bottom(self) -> i64 {
        i64::from(self.y) + i64::from(self.h)
    }

    /// True if the two share any pixel.
    pub fn overlaps(self, other: PxRect) -> bool {
        i64::from(self.x) < other.right()
            && i64::from(other.x) < self.right()
            && i64::from(self.y) < other.bottom()
            && i64::from(other.y) < self.bottom()
    }

    fn contains(self, [x, y]: [i64; 2]) -> bool {
        (i64::from(self.x)..self.right()).contains(&x)
            && (i64::from(self.y)..self.bottom()).contains(&y)
    }

    fn centre(self) -> [i64; 2] {
        [
            i64::from(self.x) + i64::from(self.w / 2),
            i64::from(self.y) + i64::from(self.h / 2),
        ]
    }
}

/// Where the two windows go ([`placement`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Placement {
    /// The presenter's window.
    pub presenter: PxRect,
    /// The audience window's new rectangle, where it must move or narrow to make room.
    pub audience: Option<PxRect>,
}

/// The least share of a lone monitor's width the presenter's window gets when it has to make
/// room beside the audience window.
const LONE_MONITOR_SHARE: f32 = 0.4;

/// Where the presenter's window of `want` pixels goes, given the `monitors` and the audience
/// window at `audience`: centred on another monitor where there is one (the laptop's screen
/// beside the projector), else beside the audience window on its monitor, on the side with
/// more room; where neither side has room, the audience window moves to the monitor's left
/// edge and narrows to leave the presenter's window at least `LONE_MONITOR_SHARE` of the
/// width. The two never overlap; with no monitors known it goes to the audience window's
/// right.
pub fn placement(monitors: &[PxRect], audience: PxRect, want: [u32; 2]) -> Placement {
    let home = monitors
        .iter()
        .copied()
        .find(|m| m.contains(audience.centre()))
        .or_else(|| monitors.iter().copied().find(|m| m.overlaps(audience)));
    let other = monitors
        .iter()
        .copied()
        .filter(|&m| Some(m) != home && !m.overlaps(audience))
        .max_by_key(|m| u64::from(m.w) * u64::from(m.h));
    let at = |x: i64, y: i64, w: u32, h: u32| PxRect {
        x: x as i32,
        y: y as i32,
        w,
        h,
    };
    if let Some(m) = other {
        let [w, h] = [want[0].min(m.w), want[1].min(m.h)];
        let x = i64::from(m.x) + i64::from((m.w - w) / 2);
        let y = i64::from(m.y) + i64::from((m.h - h) / 2);
        return Placement {
            presenter: at(x, y, w, h),
            audience: None,
        };
    }
    let Some(m) = home else {
        return Placement {
            presenter: at(audience.right(), i64::from(audience.y), want[0], want[1]),
            audience: None,
        };
    };
    let h = want[1].min(m.h);
    // The top clamped so the window stays on the monitor.
    let y = i64::from(audience.y).clamp(i64::from(m.y), m.bottom() - i64::from(h));
    let right = (m.right() - audience.right()).max(0);
    let left = (i64::from(audience.x) - i64::from(m.x)).max(0);
    let w = i64::from(want[0]);
    if right >= w || left >= w {
        let x = if right >= left {
            audience.right()
        } else {
            i64::from(audience.x) - w
        };
        return Placement {
            presenter: at(x, y, want[0], h),
            audience: None,
        };
    }
    // No room either side: the audience window to the left edge, narrowed where it must be.
    let least = ((m.w as f32 * LONE_MONITOR_SHARE) as u32).min(want[0]);
    let audience_w = audience.w.min(m.w - least);
    let presenter_w = want[0].min(m.w - audience_w);
    Placement {
        presenter: at(i64::from(m.x) + i64::from(audience_w), y, presenter_w, h),
        audience: Some(PxRect {
            x: m.x,
            w: audience_w,
            ..audience
        }),
    }
}

/// The presenter's window: its egui context and renderer, and the audience window's frame as
/// an egui texture.
pub struct Presenter {
    ctx: egui::Context,
    renderer: UiRenderer,
    format: wgpu::TextureFormat,
    /// The next screen's picture, made when the screen on show changes.
    next: Option<NextScreen>,
    /// The audience window's frame in this renderer, and the texture it was registered for (a
    /// resize makes a new one).
    audience: Option<(egui::TextureId, wgpu::Texture)>,
    /// Where the last frame put the pictures of the current and the next screen (points).
    placed: Vec<crate::ui::placed::Placed>,
}

impl Presenter {
    /// A presenter window drawing into targets of `format`.
    pub fn new(gpu: &Gpu, format: wgpu::TextureFormat) -> Self {
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::dark());
        crate::ui::fonts::install(&ctx);
        let renderer = UiRenderer::new(&gpu.device, format);
        Self {
            ctx,
            renderer,
            format,
            next: None,
            audience: None,
            placed: Vec::new(),
        }
    }

    /// Where the last frame put the pictures of the current and the next screen ("presenter:
    /// now", "presenter: next"), in points (the window is at UI scale 1).
    pub fn placed(&self) -> &[crate::ui::placed::Placed] {
        &self.placed
    }

    /// The viewer that draws the next screen's picture, once it has drawn one.
    pub fn next_viewer(&self) -> Option<&Viewer> {
        self.next.as_ref().map(|next| &next.viewer)
    }

    /// The egui context (the presenter window's egui-winit state feeds it).
    pub fn egui_ctx(&self) -> &egui::Context {
        &self.ctx
    }

    /// One frame of the presenter window into `target`: its keys go to `viewer` (as the
    /// audience window's would), then it draws what `viewer` shows now, with `audience` (the
    /// audience window's frame, drawn before this one) as the current screen's picture.
    pub fn frame(
        &mut self,
        gpu: &Gpu,
        viewer: &mut Viewer,
        input: FrameInput,
        target: &wgpu::TextureView,
        audience: &Offscreen,
    ) -> egui::PlatformOutput {
        viewer.press_keys(&input.raw.events);
        crate::text::set_lang(viewer.look().lang);
        let picture = Picture {
            texture: self.sync_audience(gpu, audience),
            size: audience.size(),
        };
        let next = self.next_picture(gpu, viewer, audience.size());
        let mut full = self.ctx.run_ui(input.raw, |ui| {
            let frame = unfilled(egui::Frame::central_panel(ui.style()));
            egui::CentralPanel::default().frame(frame).show(ui, |ui| {
                as_if_filled(ui, |ui| draw(ui, viewer, picture, next))
            });
        });
        self.placed = crate::ui::placed::take(&self.ctx);
        let encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("presenter"),
            });
        let buffer = self.renderer.paint(
            gpu,
            &self.ctx,
            &mut full,
            encoder,
            target,
            input.size_px,
            Some(panel_colour(&self.ctx)),
        );
        gpu.queue.submit([buffer]);
        full.platform_output
    }

    /// The picture of the screen after the one `viewer` shows, as the audience window of
    /// `size` pixels will show it; `None` on the last screen. It is drawn again only when
    /// what it shows changes (the screen on show, the language, stage mode, the size, a file
    /// opened in the audience window).
    fn next_picture(&mut self, gpu: &Gpu, viewer: &Viewer, size: [u32; 2]) -> Option<Picture> {
        let entry = viewer.current_index() + 1;
        if entry >= REGISTRY.len() {
            return None;
        }
        let look = viewer.look();
        let shows = (entry, look.lang, look.stage, size);
        let next = match &mut self.next {
            Some(next) => next,
            None => {
                let next = NextScreen::new(gpu, self.format, viewer);
                let id = self.renderer.register_view(&gpu.device, next.target.view());
                self.next.insert(NextScreen { id, ..next })
            }
        };
        let opened = next.viewer.follow_opened(gpu, viewer);
        if opened || next.shows != Some(shows) {
            next.draw(gpu, viewer, shows);
            self.renderer
                .replace_view(&gpu.device, next.id, next.target.view());
        }
        Some(Picture {
            texture: next.id,
            size: next.target.size(),
        })
    }

    /// The audience window's frame as this renderer's texture, registered again when it is a
    /// new texture (after a resize).
    fn sync_audience(&mut self, gpu: &Gpu, audience: &Offscreen) -> egui::TextureId {
        match &mut self.audience {
            Some((id, texture)) if texture == audience.texture() => *id,
            Some((id, texture)) => {
                self.renderer
                    .replace_view(&gpu.device, *id, audience.view());
                *texture = audience.texture().clone();
                *id
            }
            None => {
                let id = self.renderer.register_view(&gpu.device, audience.view());
                self.audience = Some((id, audience.texture().clone()));
                id
            }
        }
    }
}

/// The scale of the next screen's picture against the audience window: half its pixels each
/// way, laid out as at full size (egui at half a pixel per point), so the picture is sharp at
/// the size the presenter's window shows it and costs a quarter of a frame.
const NEXT_SCALE: f32 = 0.5;

/// The next screen's picture: a viewer of its own (its demos in their opening state, no title
/// cards, the audience viewer's measured claims, multisampling and opened files) drawn into a
/// texture.
struct NextScreen {
    viewer: Viewer,
    target: Offscreen,
    id: egui::TextureId,
    /// What the picture shows: (entry, language, stage mode, audience size in pixels).
    shows: Option<(usize, crate::text::Lang, bool, [u32; 2])>,
}

impl NextScreen {
    fn new(gpu: &Gpu, format: wgpu::TextureFormat, audience: &Viewer) -> Self {
        let msaa = match audience.msaa_samples() {
            1 => crate::render::Msaa::X1,
            _ => crate::render::Msaa::X4,
        };
        let mut viewer = Viewer::new(gpu, format, msaa);
        viewer.set_title_cards(false);
        viewer.set_deterministic(audience.deterministic());
        Self {
            viewer,
            target: Offscreen::new(gpu, [1, 1], format),
            id: egui::TextureId::default(),
            shows: None,
        }
    }

    /// Draws `shows` (its entry, in the audience's language and stage mode, laid out for the
    /// audience's size) into the target.
    fn draw(
        &mut self,
        gpu: &Gpu,
        audience: &Viewer,
        shows: (usize, crate::text::Lang, bool, [u32; 2]),
    ) {
        let (entry, lang, stage, size) = shows;
        self.shows = Some(shows);
        let px = size.map(|v| ((v as f32 * NEXT_SCALE).round() as u32).max(1));
        if self.target.size() != px {
            self.target = Offscreen::new(gpu, px, self.target.format());
        }
        self.viewer.use_claims(audience);
        self.viewer.set_look(super::Look {
            lang,
            stage,
            ..audience.look()
        });
        self.viewer.talk.current = entry;
        // Three frames, so egui's layout has settled (its first pass sizes panels and fonts).
        for _ in 0..3 {
            let mut raw = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(
                    egui::Pos2::ZERO,
                    egui::vec2(size[0] as f32, size[1] as f32) / self.viewer.gfx.ctx.zoom_factor(),
                )),
                ..Default::default()
            };
            raw.viewports
                .entry(egui::ViewportId::ROOT)
                .or_default()
                .native_pixels_per_point = Some(NEXT_SCALE);
            let input = FrameInput {
                raw,
                dt_secs: 0.0,
                size_px: px,
            };
            self.viewer.frame(gpu, input, self.target.view());
        }
        // The picture is drawn once, before any background work its demo started (a PCA fit,
        // a sweep) could finish: that work would only take a core from the audience window
        // (compression's after smoothing, skinning's after blend-space).
        self.viewer.cancel_background_work();
    }
}

/// A picture of a screen: a texture and its size in pixels.
#[derive(Clone, Copy)]
struct Picture {
    texture: egui::TextureId,
    size: [u32; 2],
}

impl Picture {
    /// The picture as large as fits `width` and `height` points, its aspect kept, recorded
    /// as `what` ([`Presenter::placed`]).
    fn show(self, ui: &mut egui::Ui, what: &str, width: f32, height: f32) {
        let [w, h] = self.size.map(|v| v.max(1) as f32);
        let scale = (width / w).min(height / h).max(0.0);
        let size = egui::vec2(w, h) * scale;
        let response = ui.add(egui::Image::new((self.texture, size)).fit_to_exact_size(size));
        crate::ui::placed::record(ui, what, response.rect);
    }
}

/// The presenter's layout: the clocks along the top; the current screen (the audience's
/// picture and its headline figures) on the left; the next screen and the notes on the right.
fn draw(ui: &mut egui::Ui, viewer: &Viewer, audience: Picture, next_picture: Option<Picture>) {
    let current = viewer.current_index();
    let entry = &REGISTRY[current];
    let big = 28.0;
    let body = 18.0;
    ui.horizontal_wrapped(|ui| {
        let clock = if viewer.deterministic() {
            "--:--:--".to_string()
        } else {
            jiff::ZonedDateTime::now().strftime("%H:%M:%S").to_string()
        };
        crate::ui::wrap::rich(ui, egui::RichText::new(clock).size(big).strong());
        ui.add_space(big);
        let talk = viewer.talk_secs();
        let elapsed = TEXT.elapsed.fill(&[
            ("elapsed", &mm_ss(talk.unwrap_or(0.0))),
            ("planned", &mm_ss(planned_secs())),
        ]);
        crate::ui::wrap::rich(ui, egui::RichText::new(elapsed).size(big));
        ui.add_space(big);
        let (text, colour) = match pace(current, talk) {
            Pace::NotStarted => (TEXT.not_started.get().to_string(), egui::Color32::GRAY),
            Pace::Ahead(by) => (
                TEXT.ahead.fill(&[("by", &mm_ss(by))]),
                egui_color(HANDLE_GREEN),
            ),
            Pace::OnTime => (TEXT.on_time.get().to_string(), egui::Color32::WHITE),
            Pace::Behind(by) => (
                TEXT.behind.fill(&[("by", &mm_ss(by))]),
                egui::Color32::from_rgb(240, 70, 60),
            ),
        };
        crate::ui::wrap::rich(ui, egui::RichText::new(text).size(big).color(colour));
    });
    let on_screen = TEXT.on_screen.fill(&[
        ("secs", &mm_ss(viewer.screen_secs())),
        ("planned", &mm_ss(f64::from(entry.minutes) * 60.0)),
    ]);
    crate::ui::wrap::rich(ui, egui::RichText::new(on_screen).size(body));
    if viewer.blacked_out() {
        crate::ui::wrap::rich(
            ui,
            egui::RichText::new(TEXT.blackout.get())
                .size(body)
                .color(egui::Color32::from_rgb(240, 70, 60)),
        );
    }
    ui.separator();
    let title = |e: &crate::demos::Entry| match REGISTRY.demo_number(e.id) {
        Some(n) => format!("{n}  {}", e.title.get()),
        None => e.title.get().to_string(),
    };
    ui.columns(2, |columns| {
        let [left, right] = columns else {
            unreachable!("two columns asked for")
        };
        let top_down = egui::Layout::top_down(egui::Align::Min);
        left.with_layout(top_down, |left| {
            crate::ui::wrap::rich(left, egui::RichText::new(TEXT.now.get()).size(body).weak());
            crate::ui::wrap::rich(left, egui::RichText::new(title(entry)).size(big).strong());
            let width = left.available_width();
            audience.show(left, "presenter: now", width, left.available_height() * 0.6);
            if viewer.title_card().is_some() {
                crate::ui::wrap::rich(left, egui::RichText::new(TEXT.card.get()).size(body).weak());
            }
            let readouts = viewer.readouts();
            crate::ui::readouts::show_headlines(left, &readouts, viewer.deterministic());
        });
        right.with_layout(top_down, |right| {
            crate::ui::wrap::rich(
                right,
                egui::RichText::new(TEXT.next.get()).size(body).weak(),
            );
            match REGISTRY.get(current + 1) {
                Some(next) => {
                    crate::ui::wrap::rich(
                        right,
                        egui::RichText::new(title(next)).size(big).strong(),
                    );
                    if let Some(picture) = next_picture {
                        let width = right.available_width() * 0.75;
                        picture.show(
                            right,
                            "presenter: next",
                            width,
                            right.available_height() * 0.35,
                        );
                    }
                    if let Some(claim) = next.claim() {
                        crate::ui::wrap::wrapped(
                            right,
                            egui::RichText::new(claim.get()).size(body),
                        );
                    }
                }
                None => {
                    crate::ui::wrap::rich(
                        right,
                        egui::RichText::new(TEXT.end.get()).size(big).weak(),
                    );
                }
            }
            right.separator();
            crate::ui::wrap::rich(
                right,
                egui::RichText::new(TEXT.notes.get()).size(body).weak(),
            );
            // The notes scroll where they are longer than the column (the conclusion's), each
            // screen's from its top.
            let scroll = format!("presenter notes {}", entry.id);
            crate::ui::placed::vertical_scroll(right, &scroll, |right| {
                crate::ui::placed::scope(right, "presenter: notes", |right| {
                    notes(right, viewer, entry, body, big * 0.9);
                });
            });
        });
    });
}

/// The speaker notes of `entry`: its claim, then the verdicts that do not simply hold, from
/// the claims rows, in amber (what to say before the demo's own point), then the notes.
fn notes(ui: &mut egui::Ui, viewer: &Viewer, entry: &crate::demos::Entry, body: f32, big: f32) {
    if let Some(claim) = entry.claim() {
        crate::ui::wrap::wrapped(ui, egui::RichText::new(claim.get()).size(body).italics());
    }
    let lang = crate::text::lang();
    for warning in crate::demos::talk::warnings(entry, viewer.claims(), lang) {
        crate::ui::wrap::wrapped(
            ui,
            egui::RichText::new(warning)
                .size(body)
                .color(crate::ui::palette::WARNING_AMBER),
        );
    }
    crate::ui::wrap::wrapped(ui, egui::RichText::new(entry.notes.get()).size(big));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pace_compares_the_clock_with_the_plan_of_the_current_screen() {
        assert_eq!(pace(3, None), Pace::NotStarted);
        // The clock starts on leaving the title: the title's minute is not in the plan.
        let start: f64 = REGISTRY[1..3]
            .iter()
            .map(|e| f64::from(e.minutes) * 60.0)
            .sum();
        assert_eq!(pace(1, Some(0.0)), Pace::OnTime);
        assert_eq!(pace(3, Some(start)), Pace::OnTime);
        let end = start + f64::from(REGISTRY[3].minutes) * 60.0;
        assert_eq!(pace(3, Some(start - 30.0)), Pace::Ahead(30.0));
        assert_eq!(pace(3, Some((start + end) / 2.0)), Pace::OnTime);
        assert_eq!(pace(3, Some(end + 90.0)), Pace::Behind(90.0));
        assert!(planned_secs() > end);
    }

    #[test]
    fn minutes_and_seconds() {
        assert_eq!(mm_ss(0.0), "0:00");
        assert_eq!(mm_ss(65.4), "1:05");
        assert_eq!(mm_ss(3600.0), "60:00");
    }
}
