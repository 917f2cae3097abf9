//! Typed ids: a target id can never be passed where a vehicle id is expected.

use serde::{Deserialize, Serialize};

macro_rules! typed_id {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        #[serde(transparent)]
        #[repr(transparent)]
        pub struct $name(pub String);

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(&self.0)
            }
        }

        impl From<&str> for $name {
            fn from(s: &str) -> Self {
                Self(s.to_owned())
            }
        }
    };
}

typed_id!(
    /// Id of a vehicle (`[[vehicle]] id`).
    VehicleId
);
typed_id!(
    /// Id of a target (`[[target]] id`).
    TargetId
);
typed_id!(
    /// Id of a threat, known or pop-up (`[[threat]] id`).
    ThreatId
);
typed_id!(
    /// Id of an obstacle (`[[obstacle]] id`).
    ObstacleId
);

/// Positions in the scenario's lists, typed so that a target's position can never index the
/// vehicles: `scenario.vehicles()[VehicleIx(0)]` is the first vehicle. They follow the file's
/// order; reports name items by their ids, never by these.
macro_rules! index_type {
    ($(#[$doc:meta])* $name:ident indexes $item:ty) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub usize);

        impl std::ops::Index<$name> for [$item] {
            type Output = $item;
            fn index(&self, i: $name) -> &$item {
                &self[i.0]
            }
        }

        /// The position as a number (model names such as `x3_v1_t0` use it).
        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                self.0.fmt(f)
            }
        }

        impl $name {
            /// Every position of a list of `n` items, in order.
            pub fn all(n: usize) -> impl Iterator<Item = Self> {
                (0..n).map(Self)
            }
        }
    };
}

index_type!(
    /// Position of a vehicle in `Scenario::vehicles()`.
    VehicleIx indexes super::Vehicle
);
index_type!(
    /// Position of a target in `Scenario::targets()`.
    TargetIx indexes super::Target
);
index_type!(
    /// Position of a threat (known or pop-up) in `Scenario::threats()`.
    ThreatIx indexes super::Threat
);
