//! AFL target: scenario bytes (TOML, or JSON when they start with `{`) → load and validate →
//! the whole plan when valid. A panic, an abort or a hang is a finding; a rejection is fine.

fn main() {
    afl::fuzz!(|data: &[u8]| {
        coplan_fuzz::check_then_plan(data);
    });
}
