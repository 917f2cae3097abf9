//! The model in free MPS (with integer markers and binary bounds), so the same instance can
//! be solved by other solvers (HiGHS, CBC, Gurobi, …).

use super::milp::{Milp, Sense};
use std::fmt::Write;

/// Free-format MPS text of `milp`.
pub fn to_mps(milp: &Milp, name: &str) -> String {
    let mut s = format!("NAME {name}\nROWS\n N obj\n");
    for r in &milp.rows {
        let t = match r.sense {
            Sense::Le => "L",
            Sense::Ge => "G",
            Sense::Eq => "E",
        };
        let _ = writeln!(s, " {t} {}", r.name);
    }
    // Column-wise coefficients.
    let mut cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); milp.len()];
    for (i, r) in milp.rows.iter().enumerate() {
        for &(j, a) in &r.coeffs {
            cols[j].push((i, a));
        }
    }
    s.push_str("COLUMNS\n");
    let mut in_int = false;
    for (j, col) in cols.iter().enumerate() {
        if milp.integer[j] != in_int {
            let kind = if milp.integer[j] { "INTORG" } else { "INTEND" };
            let _ = writeln!(s, " MARKER 'MARKER' '{kind}'");
            in_int = milp.integer[j];
        }
        let _ = writeln!(s, " {} obj {}", milp.names[j], num(milp.cost[j]));
        for &(i, a) in col {
            let _ = writeln!(s, " {} {} {}", milp.names[j], milp.rows[i].name, num(a));
        }
    }
    if in_int {
        s.push_str(" MARKER 'MARKER' 'INTEND'\n");
    }
    s.push_str("RHS\n");
    for r in milp.rows.iter().filter(|r| r.rhs != 0.0) {
        let _ = writeln!(s, " rhs {} {}", r.name, num(r.rhs));
    }
    s.push_str("BOUNDS\n");
    for j in 0..milp.len() {
        let (lo, up, name) = (milp.lower[j], milp.upper[j], &milp.names[j]);
        if milp.integer[j] && lo == 0.0 && up == 1.0 {
            let _ = writeln!(s, " BV bnd {name}");
            continue;
        }
        if lo == f64::NEG_INFINITY {
            let _ = writeln!(s, " MI bnd {name}");
        } else if lo != 0.0 {
            let _ = writeln!(s, " LO bnd {name} {}", num(lo));
        }
        if up.is_finite() {
            let _ = writeln!(s, " UP bnd {name} {}", num(up));
        }
    }
    s.push_str("ENDATA\n");
    s
}

/// Shortest exact decimal (17 significant digits round-trip).
fn num(v: f64) -> String {
    format!("{v:?}")
}
