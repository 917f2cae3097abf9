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
