//! Where each unknown sits in the state: the chain's blocks and the
//! extra (border) blocks after it.

use super::*;

impl TetherSystem {
    /// The extra blocks of this system's state.
    pub fn extras(&self) -> ExtraBlocks {
        let mut next = self.segments() + 2;
        let mut take = |on: bool| {
            on.then(|| {
                next += 1;
                next - 1
            })
        };
        let reel = take(self.tension_reel.is_some());
        let attitude_a = take(self.ends[End::A].rigid.is_some());
        let attitude_b = take(self.ends[End::B].rigid.is_some());
        ExtraBlocks {
            reel,
            attitude: Ends::new(attitude_a, attitude_b),
            count: next - self.segments() - 2,
        }
    }

    /// Chain index of end `end`'s node.
    pub fn node_of(&self, end: End) -> usize {
        match end {
            End::A => 1,
            End::B => self.segments() + 1,
        }
    }

    /// Number of segments.
    pub fn segments(&self) -> usize {
        self.seg_len.len()
    }
}
