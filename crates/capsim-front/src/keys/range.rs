//! The types of the numeric keys, each with its accepted range: a value is checked when it is
//! read, from a flag (`FromStr`), a TOML file or a Python argument (`Deserialize`), with the
//! same words. The message of a refusal is "expected …"; the caller names the field
//! ([`super::field_error`]).

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::str::FromStr;

/// What a refused value of a key's type says after its field and value: `expected …`.
pub fn expected(range: &str) -> String {
    format!("expected {range}")
}

/// The marker between a refused value and its message in a deserialiser's error
/// ([`super::field_error`] turns it into "invalid field = value: expected …").
pub const VALUE_MARK: &str = "\u{1f}";

/// How a key's value is read from data: a number as f64, a count as any integer (so that a
/// negative count is refused as out of range, with its value, not as a type error).
pub trait Wire: Sized {
    /// The form read.
    type Form: for<'de> Deserialize<'de> + fmt::Display + Copy;
    /// The value, if the form holds one.
    fn value(form: Self::Form) -> Option<Self>;
}

impl Wire for f64 {
    type Form = f64;
    fn value(form: f64) -> Option<f64> {
        Some(form)
    }
}

impl Wire for usize {
    type Form = i64;
    fn value(form: i64) -> Option<usize> {
        usize::try_from(form).ok()
    }
}

macro_rules! range_key {
    ($(#[$doc:meta])* $name:ident($inner:ty), $range:expr, |$v:ident| $ok:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
        pub struct $name($inner);

        impl $name {
            /// The accepted range, in words.
            pub const RANGE: &'static str = $range;

            /// The value, checked against [`Self::RANGE`].
            pub fn new($v: $inner) -> Result<Self, String> {
                if $ok {
                    Ok($name($v))
                } else {
                    Err(expected(Self::RANGE))
                }
            }

            /// The value.
            pub fn get(self) -> $inner {
                self.0
            }
        }

        impl FromStr for $name {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, String> {
                let value = s.trim().parse::<$inner>().map_err(|_| expected(Self::RANGE))?;
                $name::new(value)
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                self.0.fmt(f)
            }
        }

        impl Serialize for $name {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                self.0.serialize(s)
            }
        }

        impl<'de> Deserialize<'de> for $name {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let wire = <<$inner as Wire>::Form>::deserialize(d)?;
                let refuse = |e: String| serde::de::Error::custom(format!("{wire}{VALUE_MARK}{e}"));
                let value = <$inner as Wire>::value(wire).ok_or_else(|| refuse(expected(Self::RANGE)))?;
                $name::new(value).map_err(refuse)
            }
        }

        impl From<$name> for $inner {
            fn from(v: $name) -> $inner {
                v.0
            }
        }
    };
}

range_key!(
    /// The points of a look-up table's row: an integer in [2, 200].
    PointCount(usize),
    "an integer in [2, 200]",
    |v| (2..=200).contains(&v)
);

range_key!(
    /// A finite real number.
    Finite(f64),
    "a finite number",
    |v| v.is_finite()
);

range_key!(
    /// A finite number > 0.
    Positive(f64),
    "a finite number > 0",
    |v| v.is_finite() && v > 0.0
);

range_key!(
    /// The inflation ratio α of a prestressed membrane, in [0, 1]
    /// (`capsim_core::membrane::PRESTRESS_MAX`).
    Prestress(f64),
    "the inflation ratio α in [0, 1] (a = (1 + α)a₀)",
    |v| v.is_finite() && (0.0..=1.0).contains(&v)
);

range_key!(
    /// A finite number ≥ 0.
    NonNegative(f64),
    "a finite number ≥ 0",
    |v| v.is_finite() && v >= 0.0
);

range_key!(
    /// A number in [0, 1].
    UnitInterval(f64),
    "a number in [0, 1]",
    |v| (0.0..=1.0).contains(&v)
);

range_key!(
    /// A stretch > 1 (the burst criterion).
    Stretch(f64),
    "a finite stretch > 1",
    |v| v.is_finite() && v > 1.0
);

range_key!(
    /// A label clustering's strength in [0, 0.9] (`capsim3d::capsule::Clustering`).
    ClusteringStrength(f64),
    "a strength in [0, 0.9]",
    |v| (0.0..=0.9).contains(&v)
);

range_key!(
    /// A number strictly between 0 and 1 (a confinement a/R, a throat's radius).
    OpenUnit(f64),
    "a number in (0, 1)",
    |v| v > 0.0 && v < 1.0
);

range_key!(
    /// A tube capsule's confinement a/R in (0, 1.2] (`capsim::tube::spec::MAX_CONFINEMENT`;
    /// from 1 on reached by continuation in a/R).
    Confinement(f64),
    "a/R in (0, 1.2] (from 1 on reached by continuation in a/R)",
    |v| v > 0.0 && v <= capsim::tube::spec::MAX_CONFINEMENT
);

range_key!(
    /// Material points on a tube capsule's whole meridian, 8–256
    /// (`capsim::tube::spec::TUBE_NODES_RANGE`).
    TubeNodes(usize),
    "an integer in [8, 256]",
    |v| (8..=256).contains(&v)
);

range_key!(
    /// A spherical-harmonic degree p in 2–64 (`capsim3d::capsule::Resolution`).
    Degree(usize),
    "an integer in [2, 64]",
    |v| (2..=64).contains(&v)
);

range_key!(
    /// A dealiasing or quadrature degree, 2–128 (at least the degree p: checked with it).
    FineDegree(usize),
    "an integer in [degree, 128]",
    |v| (2..=128).contains(&v)
);

range_key!(
    /// Material points on the quarter meridian, 4–1024 (`capsim::problem::MIN_NODES`,
    /// `MAX_NODES`).
    Nodes(usize),
    "an integer in [4, 1024]",
    |v| (4..=1024).contains(&v)
);

/// A folder's path, not empty (`--out`, `out = "…"`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Folder(std::path::PathBuf);

impl Folder {
    /// The path.
    pub fn path(&self) -> &std::path::Path {
        &self.0
    }
}

impl FromStr for Folder {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if s.is_empty() {
            return Err(expected("a directory path"));
        }
        Ok(Folder(s.into()))
    }
}

impl<'de> Deserialize<'de> for Folder {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        text.parse()
            .map_err(|e| serde::de::Error::custom(format!("\"{text}\"{VALUE_MARK}{e}")))
    }
}

/// The plain values of a list of finite numbers.
pub fn values(v: &[Finite]) -> Vec<f64> {
    v.iter().map(|x| x.get()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flag_and_a_file_refuse_alike() {
        assert_eq!(
            "-1".parse::<Positive>(),
            Err("expected a finite number > 0".into())
        );
        assert_eq!(
            "nan".parse::<Positive>(),
            Err("expected a finite number > 0".into())
        );
        let from_file: Result<Positive, _> = serde_json::from_str("-1.0");
        let message = from_file.unwrap_err().to_string();
        assert!(message.starts_with(&format!("-1{VALUE_MARK}expected a finite number > 0")));
        assert_eq!(
            "0.9".parse::<ClusteringStrength>().map(|c| c.get()),
            Ok(0.9)
        );
        assert!("0.95".parse::<ClusteringStrength>().is_err());
        assert!("65".parse::<Degree>().is_err());
        assert_eq!("12".parse::<Degree>().map(|d| d.get()), Ok(12));
        assert!("1.0".parse::<Stretch>().is_err());
    }
}
