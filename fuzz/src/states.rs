//! A set of the states an FMU instance may be in: what the state-machine oracles of both FMI
//! versions ([`crate::oracle`], [`crate::oracle3`]) track, since an error status may leave
//! the instance where it was or move it on.

use std::marker::PhantomData;

/// The states of one state machine, in a fixed order (at most 16).
pub trait StateList: Copy + PartialEq + std::fmt::Debug + 'static {
    /// Every state.
    const ALL: &'static [Self];
}

/// A set of states of `S`.
#[derive(Debug)]
pub struct StateSet<S> {
    bits: u16,
    of: PhantomData<S>,
}

impl<S> Clone for StateSet<S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S> Copy for StateSet<S> {}

impl<S> PartialEq for StateSet<S> {
    fn eq(&self, other: &Self) -> bool {
        self.bits == other.bits
    }
}

impl<S> Eq for StateSet<S> {}

impl<S: StateList> StateSet<S> {
    fn bit(s: S) -> u16 {
        1 << S::ALL.iter().position(|&x| x == s).expect("listed")
    }

    /// No state.
    pub fn empty() -> Self {
        StateSet {
            bits: 0,
            of: PhantomData,
        }
    }

    /// Exactly `state`.
    pub fn only(state: S) -> Self {
        Self::empty().with(state)
    }

    /// This set and `state`.
    pub fn with(self, state: S) -> Self {
        StateSet {
            bits: self.bits | Self::bit(state),
            of: PhantomData,
        }
    }

    /// Both sets.
    pub fn union(self, other: Self) -> Self {
        StateSet {
            bits: self.bits | other.bits,
            of: PhantomData,
        }
    }

    /// May the instance be in `state`?
    pub fn contains(self, state: S) -> bool {
        self.bits & Self::bit(state) != 0
    }

    /// The states of the set.
    pub fn states(self) -> impl Iterator<Item = S> {
        S::ALL.iter().copied().filter(move |&s| self.contains(s))
    }

    /// The set after a call: every state of the set that `admits` it, moved by `next`, or
    /// the set `restored` in their stead (an FMU state set back); `None` when no state of
    /// the set admits the call.
    pub fn moved(
        self,
        admits: impl Fn(S) -> bool,
        next: impl Fn(S) -> S,
        restored: Option<Self>,
    ) -> Option<Self> {
        let mut moved = None;
        for s in self.states().filter(|&s| admits(s)) {
            let after = moved.unwrap_or_else(Self::empty);
            moved = Some(match restored {
                Some(r) => after.union(r),
                None => after.with(next(s)),
            });
        }
        moved
    }
}
