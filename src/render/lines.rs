//! The line renderers: thick screen-space segments, one instance each (shaders/lines.wgsl), and
//! the line batch, 1-pixel lines between shared points in one indexed draw
//! (shaders/line_batch.wgsl).

use super::{
    ColorTarget, DynamicBuffer, Gpu, LineBatch, LineSegment, PipelineSpec, scene_pipeline,
};
use std::sync::Arc;

/// Keep in sync with `Segment` in shaders/lines.wgsl.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct SegmentGpu {
    a_and_width: [f32; 4],
    b: [f32; 4],
    color: [f32; 4],
}

/// Owns the line pipeline and the per-frame segment buffer.
pub(super) struct LineRenderer {
    pipeline: wgpu::RenderPipeline,
    segments: DynamicBuffer,
    count: u32,
}

impl LineRenderer {
    pub(super) fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        target: ColorTarget,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lines.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/lines.wgsl").into()),
        });
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<SegmentGpu>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4],
        })];
        let spec = PipelineSpec {
            label: "lines",
            module: &module,
            buffers: &buffers,
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull_mode: None,
            depth_test: true,
            depth_write: true,
            blend: true,
            constants: &[],
        };
        let pipeline = scene_pipeline(device, layout, target, spec);
        Self {
            pipeline,
            segments: DynamicBuffer::new(device, "line segments"),
            count: 0,
        }
    }

    pub(super) fn prepare(&mut self, gpu: &Gpu, segments: &[LineSegment]) {
        let data: Vec<SegmentGpu> = segments
            .iter()
            .map(|s| SegmentGpu {
                a_and_width: s.a.extend(s.width_px).to_array(),
                b: s.b.extend(1.0).to_array(),
                color: s.color,
            })
            .collect();
        self.segments.write(gpu, bytemuck::cast_slice(&data));
        self.count = data.len() as u32;
    }

    pub(super) fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        if self.count == 0 {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_vertex_buffer(0, self.segments.buffer.slice(..));
        pass.draw(0..6, 0..self.count);
    }
}

/// Owns the line-batch pipeline, its point and index buffers, and the batch colour (a
/// one-instance vertex buffer, so the pipeline needs no bind group of its own).
pub(super) struct LineBatchRenderer {
    pipeline: wgpu::RenderPipeline,
    points: DynamicBuffer,
    pairs: DynamicBuffer,
    color: DynamicBuffer,
    /// The index pairs last uploaded: a frame with the same `Arc` skips the upload.
    uploaded_pairs: Option<Arc<[u32]>>,
    index_count: u32,
}

impl LineBatchRenderer {
    pub(super) fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        target: ColorTarget,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("line_batch.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/line_batch.wgsl").into()),
        });
        let buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<glam::Vec3>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x3],
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<[f32; 4]>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![1 => Float32x4],
            }),
        ];
        let spec = PipelineSpec {
            label: "line batch",
            module: &module,
            buffers: &buffers,
            topology: wgpu::PrimitiveTopology::LineList,
            cull_mode: None,
            depth_test: true,
            depth_write: true,
            // One opaque colour for the whole batch.
            blend: false,
            constants: &[],
        };
        Self {
            pipeline: scene_pipeline(device, layout, target, spec),
            points: DynamicBuffer::new(device, "line batch points"),
            pairs: DynamicBuffer::with_usage(device, "line batch pairs", wgpu::BufferUsages::INDEX),
            color: DynamicBuffer::new(device, "line batch colour"),
            uploaded_pairs: None,
            index_count: 0,
        }
    }

    pub(super) fn prepare(&mut self, gpu: &Gpu, batch: Option<&LineBatch>) {
        let Some(batch) = batch.filter(|b| !b.points.is_empty() && !b.pairs.is_empty()) else {
            self.index_count = 0;
            return;
        };
        self.points
            .write(gpu, bytemuck::cast_slice(batch.points.as_slice()));
        self.color.write(gpu, bytemuck::bytes_of(&batch.color));
        let fresh = self
            .uploaded_pairs
            .as_ref()
            .is_some_and(|p| Arc::ptr_eq(p, &batch.pairs));
        if !fresh {
            self.pairs.write(gpu, bytemuck::cast_slice(&batch.pairs));
            self.uploaded_pairs = Some(batch.pairs.clone());
        }
        self.index_count = (batch.pairs.len() / 2 * 2) as u32;
    }

    pub(super) fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        if self.index_count == 0 {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_vertex_buffer(0, self.points.buffer.slice(..));
        pass.set_vertex_buffer(1, self.color.buffer.slice(..));
        pass.set_index_buffer(self.pairs.buffer.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..self.index_count, 0, 0..1);
    }
}
