//! The one error type of afrohair. Bad input and environment problems are values, never panics.

use std::path::PathBuf;

/// Everything that can go wrong, sorted by who must act on it.
#[derive(Debug, thiserror::Error)]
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
    /// Exit code for the CLI: 2 for bad input, 3 for a missing device or display, 4 for
    /// validation errors, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input(_) => 2,
            Error::NoDevice(_) | Error::NoWindow(_) => 3,
            Error::Validation(_) => 4,
            _ => 1,
        }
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
        self.map_err(|result| Error::Vulkan { context, result })
    }
}
