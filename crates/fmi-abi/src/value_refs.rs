//! Value reference to variable, for the getters and setters of a face.
//!
//! Each face names the call through which a variable is accessed in its
//! own words (FMI 2.0's `Real`, FMI 3.0's `Float64`; FMI 2.0 reads an
//! Enumeration through `fmi2GetInteger`, FMI 3.0 through `fmi3GetInt64`):
//! the index is built with the face's `access` function and checks a
//! call's kind against it.

use std::fmt::Display;

use fmu_core::variables::ScalarVariable;

/// Variables by value reference, each with the kind of call that accesses
/// it.
#[derive(Clone, Debug)]
pub struct VariableIndex<K> {
    /// (value reference, position in the variables, access kind), sorted
    /// by value reference.
    by_vr: Vec<(u32, usize, K)>,
}

/// Why a value reference cannot be used by a call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LookupError<K> {
    /// No variable has it.
    Unknown,
    /// The variable at this position is accessed by another kind of call.
    WrongType(usize, K),
}

impl<K: Copy + PartialEq + Display> VariableIndex<K> {
    /// The index of `variables`; `Err` naming both variables when a value
    /// reference is used twice.
    pub fn new(
        variables: &[ScalarVariable],
        access: impl Fn(&ScalarVariable) -> K,
    ) -> Result<Self, String> {
        let mut by_vr: Vec<(u32, usize, K)> = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.value_reference, i, access(v)))
            .collect();
        by_vr.sort_unstable_by_key(|&(vr, i, _)| (vr, i));
        if let Some(w) = by_vr.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(format!(
                "the variable table has value reference {} twice ({:?} and {:?})",
                w[0].0, variables[w[0].1].name, variables[w[1].1].name
            ));
        }
        Ok(VariableIndex { by_vr })
    }

    /// The position of the variable of `vr`, if it is accessed by `kind`.
    pub fn find(&self, vr: u32, kind: K) -> Result<usize, LookupError<K>> {
        match self.by_vr.binary_search_by_key(&vr, |&(v, _, _)| v) {
            Err(_) => Err(LookupError::Unknown),
            Ok(pos) => {
                let (_, i, k) = self.by_vr[pos];
                if k == kind {
                    Ok(i)
                } else {
                    Err(LookupError::WrongType(i, k))
                }
            }
        }
    }

    /// [`Self::find`], with the message of a failure as `func: ...`.
    pub fn find_or_message(
        &self,
        variables: &[ScalarVariable],
        func: &str,
        vr: u32,
        kind: K,
    ) -> Result<usize, String> {
        self.find(vr, kind).map_err(|e| match e {
            LookupError::Unknown => format!("{func}: unknown value reference {vr}"),
            LookupError::WrongType(i, k) => format!(
                "{func}: value reference {vr} is variable \"{}\" of type {k}, not {kind}",
                variables[i].name
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vars() -> Vec<ScalarVariable> {
        vec![
            ScalarVariable::real("x", 5),
            ScalarVariable::integer("n", 2),
        ]
    }

    fn kind(v: &ScalarVariable) -> &'static str {
        v.kind.element_name()
    }

    #[test]
    fn lookups_and_their_messages() {
        let v = vars();
        let index = VariableIndex::new(&v, kind).unwrap();
        assert_eq!(index.find(5, "Real"), Ok(0));
        assert_eq!(index.find(2, "Integer"), Ok(1));
        assert_eq!(index.find(3, "Real"), Err(LookupError::Unknown));
        assert_eq!(
            index.find_or_message(&v, "get", 2, "Real"),
            Err("get: value reference 2 is variable \"n\" of type Integer, not Real".into())
        );
        assert_eq!(
            index.find_or_message(&v, "get", 9, "Real"),
            Err("get: unknown value reference 9".into())
        );
    }

    #[test]
    fn a_value_reference_used_twice_is_refused() {
        let mut v = vars();
        v.push(ScalarVariable::boolean("b", 5));
        let e = VariableIndex::new(&v, kind).unwrap_err();
        assert!(e.contains("value reference 5 twice"), "{e}");
    }
}
