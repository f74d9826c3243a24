//! An orbit camera around the head.

use glam::{Mat4, Vec3};

/// Orbit camera: yaw and pitch in degrees around a target, at a distance in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Degrees around the vertical axis; 0 looks at the face, 180 at the back of the head.
    pub yaw: f32,
    /// Degrees above the horizontal.
    pub pitch: f32,
    /// Metres from the target.
    pub distance: f32,
    /// Vertical field of view in degrees.
    pub fov: f32,
    /// The point looked at.
    pub target: Vec3,
}

impl Camera {
    /// Three-quarter view of the head at portrait distance.
    pub const DEFAULT: Camera = Camera {
        yaw: 35.0,
        pitch: 8.0,
        distance: 0.85,
        fov: 30.0,
        target: Vec3::new(0.0, -0.05, 0.0),
    };
}

impl Default for Camera {
    fn default() -> Self {
        Camera::DEFAULT
    }
}

impl Camera {
    /// Eye position.
    pub fn eye(&self) -> Vec3 {
        let (y, p) = (self.yaw.to_radians(), self.pitch.to_radians());
        self.target + Vec3::new(y.sin() * p.cos(), p.sin(), y.cos() * p.cos()) * self.distance
    }

    /// View-projection for Vulkan clip space (y down, depth 0..1).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let view = Mat4::look_at_rh(self.eye(), self.target, Vec3::Y);
        let mut proj = Mat4::perspective_rh(self.fov.to_radians(), aspect, 0.02, 10.0);
        proj.y_axis.y = -proj.y_axis.y;
        proj * view
    }

    /// Metres covered by one pixel at one metre from the eye, for `height` pixels.
    pub fn pixel_angle(&self, height: u32) -> f32 {
        2.0 * (0.5 * self.fov.to_radians()).tan() / height as f32
    }
}
