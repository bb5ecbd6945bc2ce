//! The outcome of a computation: one enum for every solver (transient, Newton, continuation,
//! fold, in both discretisations), with the exit status of the command line derived from it
//! (in the spirit of argmin's `core/termination.rs`: an enum, not a flag and a string).

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The surface velocity fell below the tolerance.
    Steady,
    /// The capsule keeps deforming beyond any steady state: stretch past the threshold, or still
    /// growing at t_max with no stable steady state found from the current shape.
    Burst,
    /// t_max reached while still approaching a steady state (one exists from the current shape,
    /// or the run was still relaxing).
    Unfinished,
    /// A numerical failure (NaN, tangled or crossed meridian, step-size collapse, a steady state
    /// limited by the resolution).
    Failed,
    /// A particle carried through a channel's feature reached the end of its path.
    Passed,
}

impl Status {
    /// Lower-case name used in the outputs.
    pub fn name(self) -> &'static str {
        match self {
            Status::Steady => "steady",
            Status::Burst => "burst",
            Status::Unfinished => "unfinished",
            Status::Failed => "failed",
            Status::Passed => "passed",
        }
    }
}

impl Status {
    /// Every outcome, in the order of [`Status::exit_code`].
    pub const ALL: [Status; 5] = [
        Status::Steady,
        Status::Burst,
        Status::Unfinished,
        Status::Failed,
        Status::Passed,
    ];

    /// The exit status of a command that ends with this outcome: 0 for an answer (steady;
    /// burst: the capsule has no steady state, which is an answer; passed: it went through the
    /// channel), 3 for unfinished (a budget
    /// of simulated time ran out on the way), 4 for a numerical failure. (1 is an I/O or
    /// internal error and 2 a refused input, both outside this enum.)
    pub fn exit_code(self) -> u8 {
        match self {
            Status::Steady | Status::Burst | Status::Passed => 0,
            Status::Unfinished => 3,
            Status::Failed => 4,
        }
    }

    /// The outcome of its [`Status::name`], if it is one.
    pub fn from_name(name: &str) -> Option<Status> {
        Status::ALL.into_iter().find(|s| s.name() == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_exit_codes_are_distinct_for_unanswered_outcomes() {
        for s in Status::ALL {
            assert_eq!(Status::from_name(s.name()), Some(s));
        }
        assert_eq!(Status::from_name("exploded"), None);
        let codes: Vec<u8> = Status::ALL.iter().map(|s| s.exit_code()).collect();
        assert_eq!(codes, [0, 0, 3, 4, 0]);
    }
}
