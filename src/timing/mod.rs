//! Simultaneous arrival (paper §I, §III.B): the team's time over target TOT* from each
//! member's coordination function by exact enumeration, distinct entry points on the
//! target's detection circle, path stretching by convex programs in clarabel (loiter orbits
//! as the fallback), and the turn-radius check.
//!
//! Entry points: [`coordinate`] (the plan's timing stage), [`tot_star`],
//! [`coordination_cost`], [`spread_angles`], [`redirect`], [`redirect_along_ring`],
//! [`stretch`], [`insert_loiter`], [`flyable_radius`].

mod coordination;
mod entry;
mod stretch;
mod team;

pub use coordination::{
    Criterion, MemberChoice, MemberOptions, PathTiming, TeamTot, coordination_cost, tot_star,
};
pub use entry::{angle_on, redirect, redirect_along_ring, spread_angles, spread_angles_weighted};
pub use stretch::{
    Corridor, StretchFailure, StretchSettings, Stretched, densify, flyable_radius, insert_loiter,
    stretch,
};
pub use team::{
    SPEED_RESERVE, StretchUsed, TeamStatus, TimedMember, TimedTeam, TotExplained, coordinate,
};
