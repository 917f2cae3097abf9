//! The one integration-test binary (links once on two cores). One module per stage.

mod assign;
mod campaign;
mod cli;
mod cost;
mod docs;
mod field;
mod figures;
mod fuzzed;
mod geom;
mod objectives;
mod plan;
mod progress;
mod refine;
mod roadmap;
mod robust;
mod sim;
mod solver_log;
mod suite;
mod support;
mod timing;
mod twin;
mod validation;
