//! The two ends of the tether and the data each carries.
//!
//! How many end bodies there are is data, not field names: what belongs to
//! an end is an [`Ends`] indexed by [`End`], never an `a`/`b` pair of
//! fields.

use super::rigid_body::BodyParams;
use std::ops::{Index, IndexMut};

/// One end of the tether: A holds the reel, B is the far end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum End {
    A,
    B,
}

impl End {
    /// Both ends, A first.
    pub const BOTH: [End; 2] = [End::A, End::B];

    /// 0 for A, 1 for B.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The end of index 0 (A) or 1 (B); anything else is B.
    pub const fn from_index(i: usize) -> End {
        if i == 0 {
            End::A
        } else {
            End::B
        }
    }

    /// The prefix of this end's FMI variables: `endA`, `endB`.
    pub const fn prefix(self) -> &'static str {
        match self {
            End::A => "endA",
            End::B => "endB",
        }
    }
}

/// The parameters of one end body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndParams {
    /// Mass at t = 0 (kg); A's includes the tether still on its reel.
    pub mass: f64,
    /// Drag coefficient (1).
    pub drag_coefficient: f64,
    /// Drag reference area (m^2); 0: no drag.
    pub drag_area: f64,
    /// Rigid-body description.
    pub body: BodyParams,
}

/// One `T` per end, indexed by [`End`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ends<T>(pub [T; 2]);

impl<T> Ends<T> {
    /// The values at A and B.
    pub const fn new(a: T, b: T) -> Self {
        Ends([a, b])
    }

    /// `(end, value)` for A then B.
    pub fn iter(&self) -> impl Iterator<Item = (End, &T)> {
        End::BOTH.into_iter().zip(self.0.iter())
    }

    /// `(end, value)` for A then B, mutable.
    pub fn iter_mut(&mut self) -> impl Iterator<Item = (End, &mut T)> {
        End::BOTH.into_iter().zip(self.0.iter_mut())
    }
}

impl<T> Index<End> for Ends<T> {
    type Output = T;
    fn index(&self, end: End) -> &T {
        &self.0[end.index()]
    }
}

impl<T> IndexMut<End> for Ends<T> {
    fn index_mut(&mut self, end: End) -> &mut T {
        &mut self.0[end.index()]
    }
}
