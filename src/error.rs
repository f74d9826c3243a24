//! The one error type of afrohair. Bad input and environment problems are values, never panics.

use std::path::PathBuf;

/// Everything that can go wrong, sorted by who must act on it. New kinds may be added.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The user gave a value or file that is not allowed; the message says what is.
    #[error("{0}")]
    Input(String),
    /// No usable Vulkan device, loader or layer.
    #[error("no usable Vulkan device: {0}")]
    NoDevice(String),
    /// No window can be opened (no X11 or Wayland display, or the window system refused).
    #[error("cannot open a window: {0}")]
    NoWindow(String),
    /// A Vulkan call failed.
    #[error("Vulkan error in {context}: {result}")]
    Vulkan {
        /// What we were doing.
        context: &'static str,
        /// The driver's answer.
        result: ash::vk::Result,
    },
    /// GPU memory allocation failed.
    #[error("GPU memory allocation failed for '{name}': {message}")]
    Allocation {
        /// The allocation's name.
        name: String,
        /// The allocator's message.
        message: String,
    },
    /// The GPU was lost (`VK_ERROR_DEVICE_LOST`): a driver reset, a hang, a removed card.
    #[error(
        "the GPU was lost while {0} (VK_ERROR_DEVICE_LOST): the driver reset it or it hung; \
         nothing was written. Rerun; if it happens again, lower the counts or try another \
         device (`afrohair devices`, --device)"
    )]
    DeviceLost(String),
    /// The device ran out of memory, or a request would not fit the memory afrohair allows
    /// itself.
    #[error("out of GPU memory: {0}")]
    OutOfMemory(String),
    /// Something of the machine's failed that is not the user's input: an encoder, a font,
    /// resources still held at exit.
    #[error("{0}")]
    Environment(String),
    /// The validation layer reported errors during the run.
    #[error("the Vulkan validation layer reported {0} error(s) (printed above)")]
    Validation(usize),
    /// Reading or writing a file failed.
    #[error("cannot {action} {path}: {source}")]
    Io {
        /// "read" or "write".
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
}

impl Error {
    /// Exit code for the CLI (the table in `afrohair --help`): 2 for bad input, 3 for a
    /// missing device or display, 4 for validation errors, 5 for a lost device, 6 for GPU
    /// memory exhaustion, 1 for everything else (files, the environment).
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input(_) => 2,
            Error::NoDevice(_) | Error::NoWindow(_) => 3,
            Error::Validation(_) => 4,
            Error::DeviceLost(_) => 5,
            Error::OutOfMemory(_) | Error::Allocation { .. } => 6,
            _ => 1,
        }
    }

    /// Whether the device is gone and every GPU object with it (the viewer must make a
    /// new context to go on).
    pub fn is_device_lost(&self) -> bool {
        matches!(self, Error::DeviceLost(_))
    }
}

/// Shorthand result.
pub type Result<T> = std::result::Result<T, Error>;

/// Attaches a context to a raw `vk::Result`.
pub trait VkContext<T> {
    /// Converts a Vulkan failure into [`Error::Vulkan`] naming `context`.
    fn vk(self, context: &'static str) -> Result<T>;
}

impl<T> VkContext<T> for std::result::Result<T, ash::vk::Result> {
    fn vk(self, context: &'static str) -> Result<T> {
        self.map_err(|result| match result {
            ash::vk::Result::ERROR_DEVICE_LOST => Error::DeviceLost(context.into()),
            ash::vk::Result::ERROR_OUT_OF_DEVICE_MEMORY => Error::OutOfMemory(format!(
                "the device has no memory left while {context} \
                 (VK_ERROR_OUT_OF_DEVICE_MEMORY); lower the counts or the image size"
            )),
            result => Error::Vulkan { context, result },
        })
    }
}
