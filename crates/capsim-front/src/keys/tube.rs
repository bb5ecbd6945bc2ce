//! The keys of `capsim tube` (flags, TOML keys), resolved into `capsim::tube::spec::TubeSpec`:
//! a capsule on the axis of a straight tube. Defaults: the neo-Hookean capsule at a/R = 0.9,
//! Ca_G = 0.05, inflated by α = 0.05, on 32 nodes.

use super::range::{
    Confinement, NonNegative, OpenUnit, Positive, Prestress, TubeNodes, UnitInterval,
};
use crate::CapsimError;
use capsim::geometry::channel::{Channel, Constriction, Pore, ProfileChannel};
use capsim::tube::spec::TubeSpec;
use capsim::tube::TubeResolution;
use capsim_io::table::{read_table, Column, Quantity};
use clap::Args;
use serde::{Deserialize, Serialize};

/// The default confinement a/R.
pub const DEFAULT_CONFINEMENT: f64 = 0.9;
/// The default Ca_G = μV/G_s.
pub const DEFAULT_CA_G: f64 = 0.05;
/// The default inflation ratio of a tube capsule (an uninflated capsule's rear is compressed,
/// where a membrane without bending is ill-posed).
pub const DEFAULT_TUBE_PRESTRESS: f64 = 0.05;
/// The default number of nodes on the whole meridian.
pub const DEFAULT_TUBE_NODES: usize = 32;
/// Ca_G over Ca: G_s = E_s/3.
pub const CA_G_PER_CA: f64 = 3.0;

/// The tube problem's keys, each optional.
#[derive(Debug, Clone, Default, PartialEq, Args, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TubeKeys {
    /// Confinement a/R in (0, 1.2]: the rest radius a (inflated, if prestressed) over the
    /// tube's radius R (default 0.9); a capsule that does not fit at rest (a/R ≥ 1) is reached
    /// from a/R = 0.9 by continuation in a/R at its Ca, its branch then followed down in Ca
    /// (a passage and the critical study start from rest: a/R < 1)
    #[arg(long, allow_hyphen_values = true)]
    pub confinement: Option<Confinement>,
    /// Capillary number Ca = μV/E_s (V the mean velocity), > 0; or give --ca-g.
    #[arg(long, allow_hyphen_values = true)]
    pub ca: Option<Positive>,
    /// Capillary number Ca_G = μV/G_s = 3 Ca as the tube literature uses it, > 0 (default
    /// 0.05); or give --ca.
    #[arg(long, allow_hyphen_values = true)]
    pub ca_g: Option<Positive>,
    /// Membrane law: neo-hookean, mooney or skalak.
    #[arg(long)]
    pub law: Option<String>,
    /// Mooney nonlinearity ψ' in [0, 1].
    #[arg(long, allow_hyphen_values = true)]
    pub psi: Option<UnitInterval>,
    /// Skalak area-dilatation parameter C ≥ 0.
    #[arg(long, allow_hyphen_values = true)]
    pub skalak_c: Option<NonNegative>,
    /// Prestress α in [0, 1]: the rest sphere is the stress-free one inflated by 1 + α
    /// (default 0.05; a smaller α is reached from α = 0.05 at the problem's Ca, an uninflated
    /// capsule's rear being compressed at small Ca).
    #[arg(long, allow_hyphen_values = true)]
    pub prestress: Option<Prestress>,
    /// Viscosity ratio λ (inner over outer) in [0, 1e4] (default 1): a passage's motion
    /// depends on it, the steady state in a straight tube does not (its membrane moves
    /// rigidly)
    #[arg(long, allow_hyphen_values = true)]
    pub viscosity_ratio: Option<NonNegative>,
    /// Material points on the whole meridian, 8–256 (default 32).
    #[arg(long, allow_hyphen_values = true)]
    pub nodes: Option<TubeNodes>,
    /// Locate the loss of the steady state: from the steady state at --ca (or --ca-g), walk
    /// the branch in the elongation to its fold, at N/2, 3N/4 and N nodes (N = --nodes, at
    /// least 16), and give the critical Ca with its error bar
    #[arg(long)]
    pub critical: bool,
    /// Time limit in seconds (default 900): past it the branch stops with status failed.
    #[arg(long, allow_hyphen_values = true)]
    pub max_seconds: Option<Positive>,
    /// The channel: tube (default; the steady motion in a straight tube), constriction (the
    /// cosine throat of radius --throat over |x| ≤ --throat-length), pore (a cylinder of
    /// radius --pore-radius and length --pore-length between wide tubes, corners of radius
    /// --corner) or profile (the wall r = R(x) of --wall-profile); with a constriction, a
    /// pore or a profile the capsule is carried from rest upstream of it to as far downstream
    /// (the passage)
    #[arg(long)]
    pub channel: Option<String>,
    /// A constriction's narrowest radius R_t/R in (0, 1) (required with --channel constriction)
    #[arg(long, allow_hyphen_values = true)]
    pub throat: Option<OpenUnit>,
    /// A constriction's half-length ℓ/R > 0 (default 1)
    #[arg(long, allow_hyphen_values = true)]
    pub throat_length: Option<Positive>,
    /// A pore's radius R_p/R in (0, 1) (required with --channel pore)
    #[arg(long, allow_hyphen_values = true)]
    pub pore_radius: Option<OpenUnit>,
    /// A pore's length ℓ/R, face to face (default 1)
    #[arg(long, allow_hyphen_values = true)]
    pub pore_length: Option<Positive>,
    /// A pore's corner radius c/R (default the smaller of 0.1 and its largest, half the step
    /// 1 − R_p and half the length)
    #[arg(long, allow_hyphen_values = true)]
    pub corner: Option<Positive>,
    /// With --channel profile: a table of the wall's radius along the axis, columns x and
    /// radius in one length unit (the clamped cubic spline through them, straight beyond;
    /// lengths scaled by the first radius, the inlet's R)
    #[arg(long)]
    pub wall_profile: Option<std::path::PathBuf>,
    /// A passage's final time, units R/V (default 30): reached before the capsule is through,
    /// the run is unfinished
    #[arg(long, allow_hyphen_values = true)]
    pub t_max: Option<Positive>,
}

/// The keys of a passage through a channel (none of them a straight tube's steady state's).
pub const CHANNEL_KEYS: [&str; 8] = [
    "channel",
    "wall_profile",
    "throat",
    "throat_length",
    "pore_radius",
    "pore_length",
    "corner",
    "t_max",
];

/// The default final time of a passage (units R/V).
pub const DEFAULT_PASSAGE_T_MAX: f64 = 30.0;

/// A channel a capsule passes through.
#[derive(Debug, Clone, PartialEq)]
pub enum PassageChannel {
    /// A cosine constriction.
    Constriction(Constriction),
    /// A pore.
    Pore(Pore),
    /// A wall profile from a file.
    Profile(ProfileChannel),
}

/// The columns of a wall profile's table: x and radius, lengths.
pub const PROFILE_COLUMNS: [Column; 2] = [
    Column {
        field: "x",
        quantity: Quantity::Length,
        required: true,
    },
    Column {
        field: "radius",
        quantity: Quantity::Length,
        required: true,
    },
];

/// The wall profile of the table at `path` ([`PROFILE_COLUMNS`]).
fn read_profile(path: &std::path::Path) -> Result<ProfileChannel, CapsimError> {
    // The table reader names the file `data`; here it is the wall profile.
    let table = read_table(path, &PROFILE_COLUMNS, &Default::default()).map_err(|e| match e {
        CapsimError::Refused {
            field,
            value,
            reason,
        } if field == "data" => CapsimError::Refused {
            field: "wall_profile".into(),
            value,
            reason,
        },
        CapsimError::InvalidParameter {
            field,
            value,
            expected,
        } if field == "data" => CapsimError::InvalidParameter {
            field: "wall_profile".into(),
            value,
            expected,
        },
        other => other,
    })?;
    let column = |field| table.values(field).unwrap_or(&[]);
    ProfileChannel::new(column("x"), column("radius"))
}

/// Refuses the first of `keys` given: a key of another channel than `channel`.
fn refuse_all(keys: &[(&str, Option<f64>)], channel: &str) -> Result<(), CapsimError> {
    match keys.iter().find(|(_, v)| v.is_some()) {
        Some((field, Some(v))) => Err(CapsimError::refused(
            field,
            v,
            format!("a key of another channel than {channel}"),
        )),
        _ => Ok(()),
    }
}

impl PassageChannel {
    /// The channel's geometry.
    pub fn geometry(&self) -> &dyn Channel {
        match self {
            PassageChannel::Constriction(c) => c,
            PassageChannel::Pore(p) => p,
            PassageChannel::Profile(p) => p,
        }
    }
}

impl TubeKeys {
    /// Ca = μV/E_s from `ca` or `ca_g` (not both; default Ca_G = 0.05).
    pub fn ca(&self) -> Result<f64, CapsimError> {
        match (self.ca, self.ca_g) {
            (Some(c), Some(g)) => Err(CapsimError::refused(
                "ca_g",
                g,
                format!("give Ca = μV/E_s or Ca_G = μV/G_s = 3 Ca, not both (ca = {c})"),
            )),
            (Some(c), None) => Ok(c.get()),
            (None, Some(g)) => Ok(g.get() / CA_G_PER_CA),
            (None, None) => Ok(DEFAULT_CA_G / CA_G_PER_CA),
        }
    }

    /// The specification.
    pub fn resolve(&self) -> Result<TubeSpec, CapsimError> {
        let law = capsim_core::membrane::law_spec(
            self.law.as_deref(),
            self.psi.map(|p| p.get()),
            self.skalak_c.map(|c| c.get()),
        )?;
        let spec = TubeSpec {
            confinement: self.confinement.map_or(DEFAULT_CONFINEMENT, |c| c.get()),
            law,
            prestress: self.prestress.map_or(DEFAULT_TUBE_PRESTRESS, |p| p.get()),
            ca: self.ca()?,
            nodes: self.nodes.map_or(DEFAULT_TUBE_NODES, |n| n.get()),
            resolution: TubeResolution::default(),
            viscosity_ratio: self.viscosity_ratio.map_or(1.0, |l| l.get()),
        };
        spec.validate()?;
        Ok(spec)
    }

    /// The channel of a passage (none for the straight tube's steady motion); the keys of the
    /// other channels refused, the critical study with a passage, and a/R ≥ 1 with either.
    pub fn passage_channel(&self) -> Result<Option<PassageChannel>, CapsimError> {
        let channel = self.channel.as_deref().unwrap_or("tube");
        self.check_from_rest(channel)?;
        if let (Some(path), false) = (&self.wall_profile, channel == "profile") {
            return Err(CapsimError::refused(
                "wall_profile",
                path.display(),
                "channel profile only",
            ));
        }
        let (constriction, pore) = (self.constriction_keys(), self.pore_keys());
        let channel = match channel {
            "tube" => {
                refuse_all(&constriction, "tube")?;
                refuse_all(&pore, "tube")?;
                if let Some(t) = self.t_max {
                    return Err(CapsimError::refused(
                        "t_max",
                        t.get(),
                        "a passage's (channel constriction or pore); the tube's steady state has no final time",
                    ));
                }
                return Ok(None);
            }
            "constriction" => {
                refuse_all(&pore, "constriction")?;
                self.constriction()?
            }
            "pore" => {
                refuse_all(&constriction, "pore")?;
                self.pore()?
            }
            "profile" => {
                refuse_all(&constriction, "profile")?;
                refuse_all(&pore, "profile")?;
                let path = self.wall_profile.as_deref().ok_or_else(|| {
                    CapsimError::refused_setting(
                        "wall_profile",
                        "required with channel profile: a table with the columns x and radius",
                    )
                })?;
                PassageChannel::Profile(read_profile(path)?)
            }
            other => {
                return Err(CapsimError::invalid(
                    "channel",
                    other,
                    "tube, constriction, pore or profile",
                ))
            }
        };
        if self.critical {
            return Err(CapsimError::refused(
                "critical",
                "true",
                "the loss of the steady state is a straight tube's study (channel tube)",
            ));
        }
        Ok(Some(channel))
    }

    /// Refuses a/R ≥ 1 for the studies that start from rest: a passage through `channel`
    /// (other than the straight tube) and the critical study.
    fn check_from_rest(&self, channel: &str) -> Result<(), CapsimError> {
        let confinement = self.confinement.map_or(DEFAULT_CONFINEMENT, |c| c.get());
        if confinement < 1.0 || !(self.critical || channel != "tube") {
            return Ok(());
        }
        let what = if self.critical {
            "the critical study"
        } else {
            "a passage"
        };
        Err(CapsimError::refused(
            "confinement",
            confinement,
            format!("{what} starts from rest, where a capsule fits the tube: a/R < 1"),
        ))
    }

    /// A constriction's keys, as given.
    fn constriction_keys(&self) -> [(&'static str, Option<f64>); 2] {
        [
            ("throat", self.throat.map(|p| p.get())),
            ("throat_length", self.throat_length.map(|p| p.get())),
        ]
    }

    /// A pore's keys, as given.
    fn pore_keys(&self) -> [(&'static str, Option<f64>); 3] {
        [
            ("pore_radius", self.pore_radius.map(|p| p.get())),
            ("pore_length", self.pore_length.map(|p| p.get())),
            ("corner", self.corner.map(|p| p.get())),
        ]
    }

    /// The cosine constriction of the keys (its throat required).
    fn constriction(&self) -> Result<PassageChannel, CapsimError> {
        let throat = self.throat.map(|p| p.get()).ok_or_else(|| {
            CapsimError::refused_setting(
                "throat",
                "required with channel constriction: its narrowest radius R_t/R in (0, 1)",
            )
        })?;
        let length = self.throat_length.map_or(1.0, |p| p.get());
        Ok(PassageChannel::Constriction(Constriction::new(
            throat, length,
        )?))
    }

    /// The pore of the keys (its radius required; the corner by default the smaller of 0.1
    /// and its largest).
    fn pore(&self) -> Result<PassageChannel, CapsimError> {
        let radius = self.pore_radius.map(|p| p.get()).ok_or_else(|| {
            CapsimError::refused_setting(
                "pore_radius",
                "required with channel pore: its radius R_p/R in (0, 1)",
            )
        })?;
        let length = self.pore_length.map_or(1.0, |p| p.get());
        let largest = (0.5 * (1.0 - radius)).min(0.5 * length);
        let corner = self.corner.map_or(largest.min(0.1), |p| p.get());
        Ok(PassageChannel::Pore(Pore::new(radius, length, corner)?))
    }

    /// A passage's final time (default [`DEFAULT_PASSAGE_T_MAX`]).
    pub fn t_max(&self) -> f64 {
        self.t_max.map_or(DEFAULT_PASSAGE_T_MAX, |t| t.get())
    }

    /// The time limit, seconds (default 900).
    pub fn max_seconds(&self) -> Result<f64, CapsimError> {
        crate::keys::problem2d::max_seconds(self.max_seconds.map(|s| s.get()))
    }
}
