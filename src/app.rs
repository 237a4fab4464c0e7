//! The window: winit 0.30's `ApplicationHandler` around [`Viewer::frame`].
//!
//! Surface trouble never ends the app: a lost or outdated surface is reconfigured and the frame
//! skipped, a timeout or occlusion skips the frame, and a zero-sized (minimised) window draws
//! nothing until it has a size again.

use crate::headless::save_png;
use crate::render::Gpu;
use crate::render::offscreen::{Blit, Offscreen};
use crate::shell::presenter::{Presenter, PxRect, placement};
use crate::shell::{FrameInput, Viewer};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::window::{Fullscreen, Window, WindowId};

/// What the window starts with.
#[derive(Clone, Debug, Default)]
pub struct StartOptions {
    /// Demo id to start on (default: the first, the quiz).
    pub demo: Option<String>,
    /// Files to open (`--bvh`, `--amc` + `--asf`, `--mesh`), each as its flag says.
    pub files: Vec<crate::shell::Intended>,
    /// Multisampling of the 3D view (`--msaa`).
    pub msaa: crate::render::Msaa,
    /// Language, stage mode and UI scale (`--lang`, `--stage`, `--scale`, else the settings).
    pub look: crate::shell::Look,
    /// The recent files and last folder kept from the last run.
    pub settings: crate::settings::Settings,
    /// Where the settings are saved when the window closes (`None`: nowhere).
    pub settings_path: Option<PathBuf>,
    /// Open the presenter's window too (`--presenter`).
    pub presenter: bool,
}

/// Why the window could not run.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// No display server.
    #[error(
        "no display to open a window on ({0}); run headless instead: kaiten shot --demo quiz --out quiz.png (or kaiten shot --all DIR)"
    )]
    NoDisplay(String),
    /// Window, surface or GPU creation failed.
    #[error("{0}")]
    Setup(String),
}

/// Opens the window and runs until it is closed.
pub fn run(options: StartOptions) -> Result<(), AppError> {
    let start = Instant::now();
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()));
    if cfg!(target_os = "linux") && !has_display {
        return Err(AppError::NoDisplay(
            "neither DISPLAY nor WAYLAND_DISPLAY is set".into(),
        ));
    }
    let event_loop = EventLoop::new().map_err(|e| AppError::NoDisplay(e.to_string()))?;
    let mut app = App {
        start,
        options,
        state: None,
        error: None,
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| AppError::Setup(e.to_string()))?;
    app.save_settings();
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

struct App {
    start: Instant,
    options: StartOptions,
    state: Option<State>,
    error: Option<AppError>,
}

/// Everything that exists once the window does.
struct State {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    gpu: Gpu,
    viewer: Viewer,
    egui_state: egui_winit::State,
    last_frame: Instant,
    first_frame_done: bool,
    save_next: bool,
    dropped: Vec<PathBuf>,
    /// The presenter's window (`--presenter`).
    presenter: Option<PresenterWindow>,
    /// While the presenter's window is open: the audience frame, drawn offscreen for it to
    /// show, and the pass that copies it onto this window's surface.
    mirror: Option<(Offscreen, Blit)>,
}

/// The presenter's window: its own surface and egui state, drawn after the audience window.
struct PresenterWindow {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    presenter: Presenter,
    egui_state: egui_winit::State,
}

/// A window of `attributes` with a surface for `instance`.
fn window_with_surface(
    event_loop: &ActiveEventLoop,
    instance: &wgpu::Instance,
    attributes: winit::window::WindowAttributes,
) -> Result<(Arc<Window>, wgpu::Surface<'static>), AppError> {
    let setup = |e: &dyn std::fmt::Display| AppError::Setup(e.to_string());
    let window = Arc::new(
        event_loop
            .create_window(attributes)
            .map_err(|e| setup(&e))?,
    );
    let surface = instance
        .create_surface(window.clone())
        .map_err(|e| setup(&e))?;
    Ok((window, surface))
}

/// The configuration of `surface` for `gpu` at the window's size: a non-sRGB format (egui
/// blends in gamma space), vsync.
fn configure(
    gpu: &Gpu,
    surface: &wgpu::Surface<'_>,
    window: &Window,
) -> Result<wgpu::SurfaceConfiguration, AppError> {
    let size = window.inner_size();
    let caps = surface.get_capabilities(&gpu.adapter);
    let format = caps
        .formats
        .iter()
        .copied()
        .find(|f| !f.is_srgb())
        .or_else(|| caps.formats.first().copied())
        .ok_or_else(|| AppError::Setup("the surface supports no format".into()))?;
    let default = surface
        .get_default_config(&gpu.adapter, size.width.max(1), size.height.max(1))
        .ok_or_else(|| AppError::Setup("the GPU adapter cannot draw to this window".into()))?;
    let config = wgpu::SurfaceConfiguration {
        format,
        present_mode: wgpu::PresentMode::AutoVsync,
        view_formats: vec![],
        ..default
    };
    surface.configure(&gpu.device, &config);
    Ok(config)
}

/// egui-winit's state for `window`, feeding `ctx`.
fn egui_state(ctx: &egui::Context, window: &Window, gpu: &Gpu) -> egui_winit::State {
    egui_winit::State::new(
        ctx.clone(),
        egui::ViewportId::ROOT,
        window,
        Some(window.scale_factor() as f32),
        None,
        Some(gpu.device.limits().max_texture_dimension_2d as usize),
    )
}

impl PresenterWindow {
    /// The presenter's window, placed off the audience window ([`placement`]): on another
    /// monitor where there is one, else beside it. Where the platform does not say where
    /// windows are (Wayland), the compositor places it.
    fn new(
        event_loop: &ActiveEventLoop,
        gpu: &Gpu,
        lang: crate::text::Lang,
        audience: &Window,
    ) -> Result<Self, AppError> {
        let title = crate::text::Tr::of(crate::shell::presenter::TEXT.window_title, lang);
        let scale = audience.scale_factor();
        let want = winit::dpi::LogicalSize::new(1280.0, 800.0).to_physical::<u32>(scale);
        let mut attributes = Window::default_attributes()
            .with_title(title)
            .with_inner_size(want);
        if let Ok(at) = audience.outer_position() {
            let size = audience.outer_size();
            let rect =
                |p: winit::dpi::PhysicalPosition<i32>, s: winit::dpi::PhysicalSize<u32>| PxRect {
                    x: p.x,
                    y: p.y,
                    w: s.width,
                    h: s.height,
                };
            let monitors: Vec<PxRect> = event_loop
                .available_monitors()
                .map(|m| rect(m.position(), m.size()))
                .collect();
            let place = placement(&monitors, rect(at, size), [want.width, want.height]);
            let p = place.presenter;
            attributes = attributes
                .with_position(winit::dpi::PhysicalPosition::new(p.x, p.y))
                .with_inner_size(winit::dpi::PhysicalSize::new(p.w, p.h));
            if let Some(a) = place.audience {
                audience.set_outer_position(winit::dpi::PhysicalPosition::new(a.x, a.y));
                let _ = audience.request_inner_size(winit::dpi::PhysicalSize::new(a.w, a.h));
            }
        }
        let (window, surface) = window_with_surface(event_loop, &gpu.instance, attributes)?;
        let config = configure(gpu, &surface, &window)?;
        let presenter = Presenter::new(gpu, config.format);
        let egui_state = egui_state(presenter.egui_ctx(), &window, gpu);
        Ok(Self {
            window,
            surface,
            config,
            presenter,
            egui_state,
        })
    }

    fn resize(&mut self, gpu: &Gpu, size: winit::dpi::PhysicalSize<u32>) {
        if size.width > 0 && size.height > 0 {
            self.config.width = size.width;
            self.config.height = size.height;
            self.surface.configure(&gpu.device, &self.config);
        }
    }

    /// One frame of the presenter's window, showing `audience` (the audience window's last
    /// frame); its keys go to `viewer`.
    fn redraw(&mut self, gpu: &Gpu, viewer: &mut Viewer, audience: &Offscreen) {
        let size = self.window.inner_size();
        if size.width == 0 || size.height == 0 {
            return;
        }
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&gpu.device, &self.config);
                return;
            }
            _ => return,
        };
        let input = FrameInput {
            raw: self.egui_state.take_egui_input(&self.window),
            dt_secs: 0.0,
            size_px: [self.config.width, self.config.height],
        };
        let view = frame
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let platform = self.presenter.frame(gpu, viewer, input, &view, audience);
        self.window.pre_present_notify();
        gpu.queue.present(frame);
        self.egui_state
            .handle_platform_output(&self.window, platform);
    }
}

impl State {
    fn new(event_loop: &ActiveEventLoop, options: &StartOptions) -> Result<Self, AppError> {
        let setup = |e: &dyn std::fmt::Display| AppError::Setup(e.to_string());
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_with_display_handle_from_env(
                Box::new(event_loop.owned_display_handle()),
            ));
        let title = crate::text::Tr::of(crate::shell::TEXT.app_title, options.look.lang);
        let attributes = Window::default_attributes()
            .with_title(title)
            .with_inner_size(winit::dpi::LogicalSize::new(1600.0, 900.0));
        let (window, surface) = window_with_surface(event_loop, &instance, attributes)?;
        let gpu = Gpu::new(instance, Some(&surface)).map_err(|e| setup(&e))?;
        let config = configure(&gpu, &surface, &window)?;
        let format = config.format;
        let mut viewer = Viewer::new(&gpu, format, options.msaa);
        viewer.set_look(options.look);
        viewer.set_settings(options.settings.clone());
        if let Some(id) = &options.demo {
            viewer.select(id).map_err(AppError::Setup)?;
        }
        if !options.files.is_empty() {
            // A bad file is shown in the window (the viewer keeps its error); the app runs on.
            let _ = viewer.open_as(&gpu, &options.files);
        }
        let egui_state = egui_state(viewer.egui_ctx(), &window, &gpu);
        Ok(Self {
            window,
            surface,
            config,
            gpu,
            viewer,
            egui_state,
            last_frame: Instant::now(),
            first_frame_done: false,
            save_next: false,
            dropped: Vec::new(),
            presenter: None,
            mirror: None,
        })
    }

    fn resize(&mut self, size: winit::dpi::PhysicalSize<u32>) {
        if size.width > 0 && size.height > 0 {
            self.config.width = size.width;
            self.config.height = size.height;
            self.surface.configure(&self.gpu.device, &self.config);
        }
    }

    /// This frame's egui input and the time since the previous frame.
    fn take_input(&mut self) -> FrameInput {
        let now = Instant::now();
        let dt_secs = (now - self.last_frame).as_secs_f32();
        self.last_frame = now;
        FrameInput {
            raw: self.egui_state.take_egui_input(&self.window),
            dt_secs,
            size_px: [self.config.width, self.config.height],
        }
    }

    /// One frame; returns true when the app should close.
    fn redraw(&mut self, start: Instant) -> bool {
        let size = self.window.inner_size();
        if size.width == 0 || size.height == 0 {
            return false;
        }
        if !self.dropped.is_empty() {
            let dropped = std::mem::take(&mut self.dropped);
            // The error, if any, is shown in the window.
            let _ = self.viewer.open(&self.gpu, &dropped);
        }
        if self.save_next {
            let input = self.take_input();
            // S: draw this frame into an offscreen copy of the window and save it; the next
            // frame goes to the screen again.
            self.save_next = false;
            let target = Offscreen::new(&self.gpu, input.size_px, self.config.format);
            let out = self.viewer.frame(&self.gpu, input, target.view());
            self.egui_state
                .handle_platform_output(&self.window, out.platform);
            let path = PathBuf::from(format!(
                "kaiten-{}-{}.png",
                self.viewer.current_id(),
                std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0, |d| d.as_secs())
            ));
            // Where it went (or why not) is shown on screen, not only on stderr.
            let t = &crate::shell::TEXT;
            let message = match target.read_rgba(&self.gpu) {
                Ok(rgba) => match save_png(&path, target.size(), &rgba) {
                    Ok(()) => {
                        let shown = std::path::absolute(&path).unwrap_or(path);
                        t.saved.fill(&[("path", &shown.display())])
                    }
                    Err(e) => t.save_failed.fill(&[("message", &e)]),
                },
                Err(_) => t.save_failed.fill(&[("message", &t.readback_failed.get())]),
            };
            crate::files::stderr_line(format_args!("kaiten: {message}"));
            self.viewer.notify(message);
            return out.close;
        }

        // Acquire first: a skipped frame must not consume the input or the elapsed time.
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.gpu.device, &self.config);
                return false;
            }
            _ => return false,
        };
        let input = self.take_input();
        let view = frame
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let out = match &mut self.mirror {
            // The presenter's window shows this frame: drawn offscreen, then copied here.
            Some((mirror, blit)) => {
                if mirror.size() != input.size_px {
                    *mirror = Offscreen::new(&self.gpu, input.size_px, self.config.format);
                }
                let out = self.viewer.frame(&self.gpu, input, mirror.view());
                let mut encoder =
                    self.gpu
                        .device
                        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                            label: Some("mirror"),
                        });
                blit.record(&self.gpu, &mut encoder, mirror, &view);
                self.gpu.queue.submit([encoder.finish()]);
                out
            }
            None => self.viewer.frame(&self.gpu, input, &view),
        };
        self.window.pre_present_notify();
        self.gpu.queue.present(frame);
        self.egui_state
            .handle_platform_output(&self.window, out.platform);
        if !self.first_frame_done {
            self.first_frame_done = true;
            crate::files::stderr_line(format_args!(
                "kaiten: first frame {:.0} ms after start ({})",
                start.elapsed().as_secs_f64() * 1e3,
                self.gpu.label()
            ));
        }
        if out.toggle_fullscreen {
            let next = match self.window.fullscreen() {
                Some(_) => None,
                None => Some(Fullscreen::Borderless(None)),
            };
            self.window.set_fullscreen(next);
        }
        self.save_next |= out.save_png;
        out.close
    }
}

impl App {
    /// Keeps the look, last folder and recent files for the next run; a failure is one line
    /// on stderr, never an error of the run.
    fn save_settings(&self) {
        if let (Some(state), Some(path)) = (&self.state, &self.options.settings_path)
            && let Err(e) = state.viewer.settings().save(path)
        {
            crate::files::stderr_line(format_args!(
                "kaiten: {}: cannot save the settings: {e}",
                path.display()
            ));
        }
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.state.is_some() {
            return;
        }
        match State::new(event_loop, &self.options) {
            Ok(mut state) => {
                if self.options.presenter {
                    match PresenterWindow::new(
                        event_loop,
                        &state.gpu,
                        self.options.look.lang,
                        &state.window,
                    ) {
                        Ok(p) => {
                            p.window.request_redraw();
                            // The presenter's window shows the audience window's frame.
                            let size = [state.config.width, state.config.height];
                            state.mirror = Some((
                                Offscreen::new(&state.gpu, size, state.config.format),
                                Blit::new(&state.gpu, state.config.format),
                            ));
                            state.presenter = Some(p);
                        }
                        // The talk goes on in the audience window alone.
                        Err(e) => crate::files::stderr_line(format_args!(
                            "kaiten: no presenter window: {e}"
                        )),
                    }
                }
                state.window.request_redraw();
                self.state = Some(state);
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, id: WindowId, event: WindowEvent) {
        let Some(state) = self.state.as_mut() else {
            return;
        };
        if let Some(p) = state.presenter.as_mut().filter(|p| p.window.id() == id) {
            let response = p.egui_state.on_window_event(&p.window, &event);
            match event {
                // Closing the presenter's window leaves the talk running.
                WindowEvent::CloseRequested => {
                    state.presenter = None;
                    state.mirror = None;
                }
                WindowEvent::Resized(size) => p.resize(&state.gpu, size),
                WindowEvent::RedrawRequested => {
                    if let Some((mirror, _)) = &state.mirror {
                        p.redraw(&state.gpu, &mut state.viewer, mirror);
                    }
                    p.window.request_redraw();
                }
                _ if response.repaint => p.window.request_redraw(),
                _ => {}
            }
            return;
        }
        let response = state.egui_state.on_window_event(&state.window, &event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => state.resize(size),
            WindowEvent::DroppedFile(path) => state.dropped.push(path),
            WindowEvent::RedrawRequested => {
                if state.redraw(self.start) {
                    event_loop.exit();
                }
                // The demos animate: draw continuously (vsync paces it).
                state.window.request_redraw();
            }
            _ => {}
        }
        if response.repaint {
            state.window.request_redraw();
        }
    }
}
