//! The TOML layout of a spec file (see `designer/specs/brockett.toml` for a
//! worked example). Every expression keeps its byte span, so a later error can
//! point at its line and column.

use serde::Deserialize;
use toml::Spanned;

/// An expression in the state and the parameters, as written.
pub type Expr = Spanned<String>;
/// A matrix of expressions, row by row.
pub type Matrix = Spanned<Vec<Vec<Expr>>>;

/// A whole spec file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecFile {
    /// The generated module's name (`brockett` → `brockett.rs`).
    pub name: Spanned<String>,
    /// What the plant is, for titles (default: the name).
    pub title: Option<Spanned<String>>,
    /// Which proposition the design instantiates (default `Proposition 1`).
    pub source: Option<Spanned<String>>,
    /// The state coordinates, in order.
    pub state: Spanned<Vec<Spanned<String>>>,
    /// The tuning parameters and their signs.
    #[serde(default, rename = "parameter")]
    pub parameters: Vec<ParameterSpec>,
    /// `S(x)` and optionally `A(x)`.
    pub plant: PlantSpec,
    /// `x_ℓ` and `x_0`.
    pub partition: PartitionSpec,
    /// `H_ℓ, H_0, β_ℓ, J_ℓ, R_ℓ, J_0, R_0`.
    pub design: DesignSpec,
    /// Closed forms to verify.
    #[serde(default)]
    pub claims: ClaimsSpec,
    /// The plant's own coordinates, when `S` is given in them rather than in
    /// the design coordinates `state`.
    pub coordinates: Option<CoordinatesSpec>,
}

/// `[coordinates]`: `x = φ(z)` and its inverse, both polynomial. `plant.S` is
/// then written in the original coordinates `z`; everything in `[design]`,
/// `[partition]` and `[claims]` in the design coordinates `x` (`state`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoordinatesSpec {
    /// The plant's own coordinates `z`, in order.
    pub original: Spanned<Vec<Spanned<String>>>,
    /// `x = φ(z)`: one expression in `z` per design coordinate.
    pub to_design: Spanned<Vec<Expr>>,
    /// `z = φ⁻¹(x)`: one expression in `x` per original coordinate.
    pub to_original: Spanned<Vec<Expr>>,
}

/// One `[[parameter]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// Its name (a Rust identifier; a Greek letter's name is printed as the letter).
    pub name: Spanned<String>,
    /// `"> 0"` or `">= 0"`.
    pub sign: Spanned<String>,
    /// Its doc comment in the generated `Params`.
    pub doc: Option<Spanned<String>>,
}

/// `[plant]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantSpec {
    /// `S(x)`, `n × m`.
    #[serde(rename = "S")]
    pub s: Matrix,
    /// `A(x)`, `n × (n − m)`; computed when absent.
    #[serde(rename = "A")]
    pub a: Option<Matrix>,
}

/// `[partition]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartitionSpec {
    /// The coordinates of `x_ℓ`, in order.
    pub ell: Spanned<Vec<Spanned<String>>>,
    /// The coordinates of `x_0`, in order.
    pub zero: Spanned<Vec<Spanned<String>>>,
}

/// `[design]`. Expressions here may use `Hs = H_ell − target`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSpec {
    /// `H_ℓ(x_ℓ)`.
    #[serde(rename = "H_ell")]
    pub h_ell: Expr,
    /// `H_0(x_0)`.
    #[serde(rename = "H_zero")]
    pub h_zero: Expr,
    /// The target level `β_ℓ` (default: the parameter `beta`).
    pub target: Option<Expr>,
    /// `J_ℓ`, `n_ℓ × n_ℓ`, skew.
    #[serde(rename = "J_ell")]
    pub j_ell: Matrix,
    /// `R_ℓ`, `n_ℓ × n_ℓ`.
    #[serde(rename = "R_ell")]
    pub r_ell: Matrix,
    /// `J_0`, `n_0 × n_0`, skew.
    #[serde(rename = "J_zero")]
    pub j_zero: Matrix,
    /// `R_0`, `n_0 × n_0`.
    #[serde(rename = "R_zero")]
    pub r_zero: Matrix,
    /// `"polynomial"` (default) or `"rational"`: whether a rational law with a
    /// denominator proven never to vanish is acceptable.
    pub law: Option<Spanned<String>>,
}

/// `[claims]`: closed forms the design is stated to yield (all optional).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClaimsSpec {
    /// `u_ES`, one entry per input.
    pub energy_shaping: Option<Spanned<Vec<Expr>>>,
    /// `u_EPD`, one entry per input.
    pub pumping_damping: Option<Spanned<Vec<Expr>>>,
    /// `Ḣs`.
    pub shifted_energy_rate: Option<Expr>,
    /// `ẋ_0`, one entry per coordinate of `x_0`.
    pub zero_dynamics: Option<Spanned<Vec<Expr>>>,
    /// `Q`.
    pub dissipation: Option<Expr>,
}
