//! Simultaneous arrival (paper §I, §III.B): the team's time over target TOT* from each
//! member's coordination function, by exact enumeration.
//!
//! Entry points: [`tot_star`], [`coordination_cost`].
//!
//! Status: the coordination function and TOT* (issue #6, item 1). Entry points on the
//! detection circle, path stretching by convex programs, turn feasibility and `coplan timing`
//! are still to come.

mod coordination;

pub use coordination::{
    Criterion, MemberChoice, MemberOptions, PathTiming, TeamTot, coordination_cost, tot_star,
};
