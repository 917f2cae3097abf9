//! # coplan — cooperative trajectory planning for teams of unmanned air vehicles
//!
//! A team must reach defended targets at the same time while staying out of radar threat
//! areas (Eun & Bang, AIAA 2004-6529). Data flows one way:
//! [`scenario`] → candidate paths → [`cost`] → assignment → timing → reports ([`report`]).
//! [`geom`], [`scenario`] and [`error`] are the floor everything stands on.

pub mod assign;
pub mod candidates;
pub mod cost;
pub mod error;
pub mod field;
pub mod flyable;
pub mod gate;
pub mod generator;
pub mod geom;
pub mod plan;
pub mod report;
pub mod roadmap;
pub mod scenario;
pub mod sim;
pub mod timing;

pub use error::{Error, Issue, Result, Rule};
pub use scenario::Scenario;
