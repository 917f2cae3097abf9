//! A small mixed-integer linear program: variables with bounds and integrality, linear rows,
//! a linear objective to minimise. Built by `model.rs`, solved by `bnb.rs`, exported by
//! `export.rs`.

/// The sense of a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    /// a·x ≤ rhs
    Le,
    /// a·x = rhs
    Eq,
    /// a·x ≥ rhs
    Ge,
}

/// One constraint row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Name (for MPS).
    pub name: String,
    /// Sparse coefficients (variable, value).
    pub coeffs: Vec<(usize, f64)>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub rhs: f64,
}

/// min cost·x subject to the rows and lower ≤ x ≤ upper, x_j integer where `integer[j]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Milp {
    /// Variable names (for MPS).
    pub names: Vec<String>,
    /// Objective coefficients.
    pub cost: Vec<f64>,
    /// Lower bounds.
    pub lower: Vec<f64>,
    /// Upper bounds.
    pub upper: Vec<f64>,
    /// Integrality.
    pub integer: Vec<bool>,
    /// Constraint rows.
    pub rows: Vec<Row>,
}

impl Milp {
    /// Adds a variable; returns its index.
    pub fn var(&mut self, name: String, cost: f64, lower: f64, upper: f64, integer: bool) -> usize {
        self.names.push(name);
        self.cost.push(cost);
        self.lower.push(lower);
        self.upper.push(upper);
        self.integer.push(integer);
        self.names.len() - 1
    }

    /// Adds a row.
    pub fn row(&mut self, name: String, coeffs: Vec<(usize, f64)>, sense: Sense, rhs: f64) {
        self.rows.push(Row {
            name,
            coeffs,
            sense,
            rhs,
        });
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// No variables.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// cost·x.
    pub fn objective(&self, x: &[f64]) -> f64 {
        self.cost.iter().zip(x).map(|(c, v)| c * v).sum()
    }

    /// Largest violation of any row or bound by `x` (0 when feasible). A row's violation is
    /// relative to its scale 1 + |rhs| + Σ|a_j·x_j|, as an interior-point solution's accuracy
    /// is (big-M timing rows carry terms of hundreds of seconds).
    pub fn violation(&self, x: &[f64]) -> f64 {
        let rows = self.rows.iter().map(|r| {
            let lhs: f64 = r.coeffs.iter().map(|&(j, a)| a * x[j]).sum();
            let scale =
                1.0 + r.rhs.abs() + r.coeffs.iter().map(|&(j, a)| (a * x[j]).abs()).sum::<f64>();
            let v = match r.sense {
                Sense::Le => (lhs - r.rhs).max(0.0),
                Sense::Ge => (r.rhs - lhs).max(0.0),
                Sense::Eq => (lhs - r.rhs).abs(),
            };
            v / scale
        });
        let bounds =
            (0..self.len()).map(|j| (self.lower[j] - x[j]).max(x[j] - self.upper[j]).max(0.0));
        rows.chain(bounds).fold(0.0, f64::max)
    }
}
