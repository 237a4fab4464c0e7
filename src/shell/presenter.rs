//! The presenter's window (`kaiten --presenter`, `kaiten shot --view presenter`): for the
//! laptop screen while the audience window is on the projector. It shows the current screen
//! (its live 3D view and headline figures), the next one, the current entry's speaker notes,
//! a clock, the elapsed time and a pacing timer against the talk's plan
//! ([`crate::demos::Entry::minutes`]), and it takes the same keys as the audience window.
//!
//! It has an egui context and renderer of its own and reads the [`Viewer`]; the audience
//! window's frame runs first, so the 3D view it shows is the one the audience sees.

use super::viewer::{FrameInput, Viewer, as_if_filled, panel_colour, unfilled};
use crate::demos::REGISTRY;
use crate::painter::UiRenderer;
use crate::render::Gpu;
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

/// The presenter's window: its egui context and renderer, and the audience's 3D view as an
/// egui texture.
pub struct Presenter {
    ctx: egui::Context,
    renderer: UiRenderer,
    /// The audience view's texture in this renderer, and the viewer's scene generation it was
    /// registered at (a resize makes a new one).
    scene: Option<(egui::TextureId, u64)>,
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
            scene: None,
        }
    }

    /// The egui context (the presenter window's egui-winit state feeds it).
    pub fn egui_ctx(&self) -> &egui::Context {
        &self.ctx
    }

    /// One frame of the presenter window into `target`: its keys go to `viewer` (as the
    /// audience window's would), then it draws what `viewer` shows now. Run it after the
    /// audience window's frame.
    pub fn frame(
        &mut self,
        gpu: &Gpu,
        viewer: &mut Viewer,
        input: FrameInput,
        target: &wgpu::TextureView,
    ) -> egui::PlatformOutput {
        viewer.press_keys(&input.raw.events);
        crate::text::set_lang(viewer.look().lang);
        self.sync_scene(gpu, viewer);
        let scene = self.scene.map(|(id, _)| id);
        let mut full = self.ctx.run_ui(input.raw, |ui| {
            let frame = unfilled(egui::Frame::central_panel(ui.style()));
            egui::CentralPanel::default()
                .frame(frame)
                .show(ui, |ui| as_if_filled(ui, |ui| draw(ui, viewer, scene)));
        });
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

    /// Registers (again, after a resize) the audience's 3D view with this renderer.
    fn sync_scene(&mut self, gpu: &Gpu, viewer: &Viewer) {
        let Some((view, generation)) = viewer.scene_view() else {
            return;
        };
        match self.scene {
            Some((_, g)) if g == generation => {}
            Some((id, _)) => {
                self.renderer.replace_view(&gpu.device, id, view);
                self.scene = Some((id, generation));
            }
            None => {
                let id = self.renderer.register_view(&gpu.device, view);
                self.scene = Some((id, generation));
            }
        }
    }
}

/// The presenter's layout: the clocks along the top; the current screen (3D view and headline
/// figures) on the left; the next screen and the notes on the right.
fn draw(ui: &mut egui::Ui, viewer: &Viewer, scene: Option<egui::TextureId>) {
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
            if let Some(texture) = scene {
                let aspect = viewer.view_rect().aspect_ratio().max(0.1);
                let width = left.available_width();
                let size = egui::vec2(width, (width / aspect).min(left.available_height() * 0.6));
                left.add(egui::Image::new((texture, size)).fit_to_exact_size(size));
            }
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
            if let Some(claim) = entry.claim() {
                crate::ui::wrap::wrapped(
                    right,
                    egui::RichText::new(claim.get()).size(body).italics(),
                );
            }
            // The verdicts that do not simply hold come first, from the claims rows, in amber:
            // what to say before the demo's own point.
            let lang = crate::text::lang();
            for warning in crate::demos::talk::warnings(entry, viewer.claims(), lang) {
                crate::ui::wrap::wrapped(
                    right,
                    egui::RichText::new(warning)
                        .size(body)
                        .color(crate::ui::palette::WARNING_AMBER),
                );
            }
            crate::ui::wrap::wrapped(
                right,
                egui::RichText::new(entry.notes.get()).size(big * 0.9),
            );
        });
    });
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
