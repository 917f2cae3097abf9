//! Simultaneous arrival (paper §I, §III.B): the team's time over target TOT* from each
//! member's coordination function, by exact enumeration.
//!
//! Entry points: [`tot_star`], [`coordination_cost`], [`spread_angles`], [`redirect`].
//!
//! Status (issue #6): the coordination function and TOT* (item 1) and distinct entry points
//! (item 2). Path stretching by convex programs, turn feasibility and `coplan timing` are still
//! to come.

mod coordination;
mod entry;

pub use coordination::{
    Criterion, MemberChoice, MemberOptions, PathTiming, TeamTot, coordination_cost, tot_star,
};
pub use entry::{angle_on, redirect, spread_angles};
