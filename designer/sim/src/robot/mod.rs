//! Wheeled robots in their own coordinates: the unicycle, the kinematic car
//! and the car with one trailer, driven by the certified chained-form EPD
//! laws through the textbook change of coordinates ([`reference`](mod@reference)), and for
//! the unicycle two polar-coordinate baselines.

pub mod baselines;
pub mod cli;
pub mod integrate;
pub mod law;
pub mod model;
pub mod parking;
pub mod plot;
pub mod reference;
pub mod summary;

pub use law::{Law, UnicycleLaw, epd};
pub use model::{Domain, Robot, wrap};
pub use reference::Gains;
