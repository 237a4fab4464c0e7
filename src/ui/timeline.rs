//! Playback state of a clip and its egui controls: play/pause, scrub, speed, loop.

/// A playhead over `[0, duration_secs]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Timeline {
    /// Current time.
    pub time_secs: f32,
    /// Length of the clip (at least one frame's worth, never 0).
    pub duration_secs: f32,
    /// Whether [`Timeline::advance`] moves the playhead.
    pub playing: bool,
    /// Playback rate (1 = real time).
    pub speed: f32,
    /// Wrap at the end instead of stopping.
    pub looping: bool,
}

impl Timeline {
    /// A looping timeline at 0 that plays at real time. Durations under 1 ms become 1 ms so
    /// wrapping is always defined.
    pub fn new(duration_secs: f32) -> Self {
        Self {
            time_secs: 0.0,
            duration_secs: duration_secs.max(1e-3),
            playing: true,
            speed: 1.0,
            looping: true,
        }
    }

    /// Moves the playhead by `dt_secs × speed` when playing; wraps or stops at the ends.
    pub fn advance(&mut self, dt_secs: f32) {
        if !self.playing || !dt_secs.is_finite() {
            return;
        }
        let t = self.time_secs + dt_secs * self.speed;
        if self.looping {
            self.time_secs = t.rem_euclid(self.duration_secs);
        } else {
            self.time_secs = t.clamp(0.0, self.duration_secs);
            if t >= self.duration_secs || t <= 0.0 {
                self.playing = false;
            }
        }
    }

    /// One row of controls: play/pause at the left, speed and loop at the right, the scrub bar
    /// taking the width between them (a row that wrapped would cost the plots under it a row).
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let text = &super::widgets::TEXT;
            let label = if self.playing { text.pause } else { text.play }.get();
            if ui
                .button(label)
                .on_hover_text(super::widgets::TEXT.space_key.get())
                .clicked()
            {
                self.playing = !self.playing;
            }
            let right = egui::Layout::right_to_left(egui::Align::Center);
            ui.with_layout(right, |ui| {
                ui.checkbox(&mut self.looping, text.looping.get());
                ui.add(
                    egui::DragValue::new(&mut self.speed)
                        .custom_formatter(crate::ui::widgets::typeset)
                        .range(-4.0..=4.0)
                        .speed(0.01)
                        .suffix("×"),
                );
                crate::ui::wrap::rich(ui, text.speed.get());
                // The scrub bar and its value box, left to right, in what is left.
                let rest = egui::vec2(ui.available_width(), ui.spacing().interact_size.y);
                let left = egui::Layout::left_to_right(egui::Align::Center);
                ui.allocate_ui_with_layout(rest, left, |ui| {
                    let value = self.value_width(ui);
                    ui.spacing_mut().slider_width =
                        (rest.x - value - ui.spacing().item_spacing.x).max(40.0);
                    ui.add(
                        egui::Slider::new(&mut self.time_secs, 0.0..=self.duration_secs)
                            .custom_formatter(crate::ui::widgets::typeset)
                            .suffix(" s")
                            .fixed_decimals(2),
                    );
                });
            });
        });
    }

    /// The width of the scrub bar's value box at its widest: a time with the duration's
    /// whole seconds and three decimals (four significant digits at most are shown).
    fn value_width(&self, ui: &egui::Ui) -> f32 {
        let widest = format!("{}.000 s", self.duration_secs.floor());
        let text = egui::WidgetText::from(widest).into_galley(
            ui,
            Some(egui::TextWrapMode::Extend),
            f32::INFINITY,
            egui::TextStyle::Button,
        );
        (text.size().x + 2.0 * ui.spacing().button_padding.x).max(ui.spacing().interact_size.x)
    }
}
