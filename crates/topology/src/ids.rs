//! Typed indices of the items of a network: each is the item's position
//! among the items of its kind in the file (0 for the first `[[point]]`),
//! so an id stays the same when items are appended to the file. Value
//! references of later slices are assigned from them.

use std::fmt;

macro_rules! id {
    ($(#[$doc:meta])* $name:ident, $kind:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub struct $name(usize);

        impl $name {
            /// The id of the item at `index` in file order.
            pub const fn new(index: usize) -> Self {
                $name(index)
            }

            /// The position in file order, an index into the topology's
            /// list of this kind.
            pub const fn index(self) -> usize {
                self.0
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "{}[{}]", $kind, self.0)
            }
        }
    };
}

id!(
    /// A `[[material]]` (line type).
    MaterialId,
    "material"
);
id!(
    /// A `[[point]]`.
    PointId,
    "point"
);
id!(
    /// A `[[body]]`.
    BodyId,
    "body"
);
id!(
    /// A `[[line]]`.
    LineId,
    "line"
);
