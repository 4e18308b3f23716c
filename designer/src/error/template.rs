//! A file template that failed to produce Rust (a bug of the designer).

/// Why a template could not be turned into a Rust file.
#[derive(Debug, thiserror::Error)]
pub enum TemplateError {
    /// tera failed to render.
    #[error("template {name}: {message}")]
    Render {
        /// The template.
        name: &'static str,
        /// tera's message, with its causes.
        message: String,
    },
    /// The rendered text is not a Rust file.
    #[error("template {name} rendered invalid Rust: {message}")]
    Parse {
        /// The template.
        name: &'static str,
        /// syn's message.
        message: String,
    },
}
