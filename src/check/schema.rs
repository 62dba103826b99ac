//! Field schemas: for every declaration kind, its fields with their type (dimension), default,
//! bounds and a one-line doc. Declared once here; the checker enforces them and
//! `docs/language.md`'s field tables are generated from them (a test keeps the two equal).

use crate::units::Dimension;

/// What a field holds.
#[derive(Clone, Copy, Debug)]
pub enum FieldType {
    /// A quantity of this dimension (`Dimension::NONE`: a plain number).
    Quantity(Dimension),
    /// A whole number.
    Count,
    /// One of these words.
    Choice(&'static [&'static str]),
    /// The name of a declaration of this kind.
    Name(NameKind),
    /// A place on the rotor: a named node, element or sensor, or `node(N)`.
    Place,
    /// `start to stop step step`, of this dimension.
    Range(Dimension),
    /// A list of quantities, or a single one (read as a list of one).
    List(Dimension),
    /// A list of whole numbers.
    CountList,
    /// A nested record with these fields.
    Record(&'static [FieldSpec]),
    /// `element.field`: what a convergence study varies.
    Path,
    /// A quantity of this dimension, or a `table { speed: […], value: […] }` of them over spin
    /// speed.
    Coefficient(Dimension),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameKind {
    Material,
    Fluid,
    Sensor,
    Amplifier,
    Controller,
    Pedestal,
}

#[derive(Clone, Copy, Debug)]
pub enum FieldDefault {
    Required,
    /// May be left out; the element says what that means.
    Optional,
    Scalar(f64),
    Count(u64),
    Choice(&'static str),
    List(&'static [f64]),
}

/// A bound in SI; `Incl(0.0)` means ≥ 0, `Excl(0.0)` means > 0.
#[derive(Clone, Copy, Debug)]
pub enum Bound {
    None,
    Incl(f64),
    Excl(f64),
}

#[derive(Clone, Copy, Debug)]
pub struct FieldSpec {
    pub name: &'static str,
    pub ty: FieldType,
    pub default: FieldDefault,
    pub min: Bound,
    pub max: Bound,
    /// The unit bounds and defaults are shown in (`N/m`), empty for plain numbers.
    pub unit: &'static str,
    pub doc: &'static str,
}

/// A declaration kind and its fields.
#[derive(Clone, Copy, Debug)]
pub struct Schema {
    pub kind: &'static str,
    pub doc: &'static str,
    pub fields: &'static [FieldSpec],
}

impl Schema {
    pub fn field(&self, name: &str) -> Option<&'static FieldSpec> {
        self.fields.iter().find(|f| f.name == name)
    }
}

/// Most shaft elements one segment may be meshed into.
pub const MAX_SHAFT_ELEMENTS: u64 = 100_000;
/// Most radial elements of one flexible disk.
pub const MAX_DISK_ELEMENTS: u64 = 1_000;
/// Most modes a study may ask for.
pub const MAX_MODES: u64 = 1_000;

const fn f(
    name: &'static str,
    ty: FieldType,
    default: FieldDefault,
    unit: &'static str,
    doc: &'static str,
) -> FieldSpec {
    FieldSpec {
        name,
        ty,
        default,
        min: Bound::None,
        max: Bound::None,
        unit,
        doc,
    }
}

impl FieldSpec {
    const fn min(mut self, b: Bound) -> FieldSpec {
        self.min = b;
        self
    }
    const fn max(mut self, b: Bound) -> FieldSpec {
        self.max = b;
        self
    }
}

use Bound::{Excl, Incl};
use FieldDefault::{Optional, Required};
use FieldType::{Count, Quantity as Q};

const POSITIVE: Bound = Excl(0.0);
const NON_NEGATIVE: Bound = Incl(0.0);

const fn positive(name: &'static str, dim: Dimension, unit: &'static str, doc: &'static str) -> FieldSpec {
    f(name, Q(dim), Required, unit, doc).min(POSITIVE)
}

const fn non_negative(
    name: &'static str,
    dim: Dimension,
    default: FieldDefault,
    unit: &'static str,
    doc: &'static str,
) -> FieldSpec {
    f(name, Q(dim), default, unit, doc).min(NON_NEGATIVE)
}

// ── Materials and fluids ───────────────────────────────────────────────────────────────────────

pub const MATERIAL: Schema = Schema {
    kind: "material",
    doc: "A linear-elastic isotropic material.",
    fields: &[
        positive("E", Dimension::PRESSURE, "Pa", "Young's modulus"),
        f("nu", Q(Dimension::NONE), Required, "", "Poisson's ratio")
            .min(Incl(0.0))
            .max(Excl(0.5)),
        positive("rho", Dimension::DENSITY, "kg/m^3", "density"),
    ],
};

pub const FLUID: Schema = Schema {
    kind: "fluid",
    doc: "A Bingham ER fluid: yield stress tau_y = alpha * (E / field_ref)^beta, plastic viscosity eta.",
    fields: &[
        non_negative(
            "alpha",
            Dimension::PRESSURE,
            Required,
            "Pa",
            "yield stress at the reference field",
        ),
        f("beta", Q(Dimension::NONE), Required, "", "exponent of the yield law").min(NON_NEGATIVE),
        positive(
            "field_ref",
            Dimension::ELECTRIC_FIELD,
            "kV/mm",
            "reference field of the yield law",
        ),
        non_negative("eta", Dimension::VISCOSITY, Required, "Pa*s", "plastic viscosity"),
    ],
};

// ── Rotor elements ─────────────────────────────────────────────────────────────────────────────

pub const THEORIES: &[&str] = &["timoshenko", "rayleigh", "euler_bernoulli"];

pub const SHAFT: Schema = Schema {
    kind: "shaft",
    doc: "A shaft segment between two named nodes, meshed into equal beam elements.",
    fields: &[
        positive("diameter", Dimension::LENGTH, "mm", "outer diameter"),
        non_negative(
            "inner_diameter",
            Dimension::LENGTH,
            FieldDefault::Scalar(0.0),
            "mm",
            "bore diameter (0: solid)",
        ),
        f(
            "material",
            FieldType::Name(NameKind::Material),
            Required,
            "",
            "material of the shaft",
        ),
        f(
            "elements",
            Count,
            FieldDefault::Count(1),
            "",
            "number of equal beam elements",
        )
        .min(Incl(1.0))
        .max(Incl(MAX_SHAFT_ELEMENTS as f64)),
        f(
            "theory",
            FieldType::Choice(THEORIES),
            FieldDefault::Choice("timoshenko"),
            "",
            "beam theory",
        ),
    ],
};

pub const DISK: Schema = Schema {
    kind: "disk",
    doc: "A rigid disk: give `mass`, `ip` and `id`, or `outer_radius`, `thickness` and `material`.",
    fields: &[
        f("mass", Q(Dimension::MASS), Optional, "kg", "mass").min(POSITIVE),
        f(
            "ip",
            Q(Dimension::MOMENT_OF_INERTIA),
            Optional,
            "kg*m^2",
            "polar moment of inertia",
        )
        .min(NON_NEGATIVE),
        f(
            "id",
            Q(Dimension::MOMENT_OF_INERTIA),
            Optional,
            "kg*m^2",
            "diametral moment of inertia",
        )
        .min(NON_NEGATIVE),
        f(
            "inner_radius",
            Q(Dimension::LENGTH),
            Optional,
            "mm",
            "bore radius (geometric form; default 0)",
        )
        .min(NON_NEGATIVE),
        f(
            "outer_radius",
            Q(Dimension::LENGTH),
            Optional,
            "mm",
            "outer radius (geometric form)",
        )
        .min(POSITIVE),
        f(
            "thickness",
            Q(Dimension::LENGTH),
            Optional,
            "mm",
            "axial thickness (geometric form)",
        )
        .min(POSITIVE),
        f(
            "material",
            FieldType::Name(NameKind::Material),
            Optional,
            "",
            "material (geometric form)",
        ),
    ],
};

pub const FLEXIBLE_DISK: Schema = Schema {
    kind: "flexible_disk",
    doc: "A flexible annular plate (Kirchhoff, one nodal diameter) clamped to its node.",
    fields: &[
        positive("inner_radius", Dimension::LENGTH, "mm", "bore radius"),
        positive("outer_radius", Dimension::LENGTH, "mm", "outer radius"),
        positive("thickness", Dimension::LENGTH, "mm", "plate thickness"),
        f(
            "material",
            FieldType::Name(NameKind::Material),
            Required,
            "",
            "plate material",
        ),
        f(
            "clamp_radius",
            Q(Dimension::LENGTH),
            Optional,
            "mm",
            "radius to which the collar holds the plate rigid (default: inner_radius)",
        )
        .min(POSITIVE),
        non_negative(
            "clamp_thickness",
            Dimension::LENGTH,
            FieldDefault::Scalar(0.0),
            "mm",
            "axial thickness of the rigid collar",
        ),
        f(
            "elements",
            Count,
            FieldDefault::Count(2),
            "",
            "radial plate elements from the clamp to the rim",
        )
        .min(Incl(1.0))
        .max(Incl(MAX_DISK_ELEMENTS as f64)),
    ],
};

/// A support's stiffness and damping: isotropic `k`, `c`, or the 2×2 matrices in the fixed
/// frame's lateral axes (force on the shaft −K·[Y, Z] − C·[Ẏ, Ż]), each coefficient constant or
/// tabulated over spin speed. Direct terms are non-negative; cross-coupled ones take any sign.
macro_rules! support_fields {
    ($($extra:expr),* $(,)?) => {
        &[
            non_negative("k", Dimension::STIFFNESS, Optional, "N/m", "isotropic stiffness"),
            non_negative("c", Dimension::DAMPING, Optional, "N*s/m", "isotropic damping (default 0 with `k`)"),
            coefficient("kyy", Dimension::STIFFNESS, "N/m", "direct stiffness, Y").min(NON_NEGATIVE),
            coefficient("kyz", Dimension::STIFFNESS, "N/m", "cross-coupled stiffness: Y force per Z displacement"),
            coefficient("kzy", Dimension::STIFFNESS, "N/m", "cross-coupled stiffness: Z force per Y displacement"),
            coefficient("kzz", Dimension::STIFFNESS, "N/m", "direct stiffness, Z").min(NON_NEGATIVE),
            coefficient("cyy", Dimension::DAMPING, "N*s/m", "direct damping, Y").min(NON_NEGATIVE),
            coefficient("cyz", Dimension::DAMPING, "N*s/m", "cross-coupled damping: Y force per Z velocity"),
            coefficient("czy", Dimension::DAMPING, "N*s/m", "cross-coupled damping: Z force per Y velocity"),
            coefficient("czz", Dimension::DAMPING, "N*s/m", "direct damping, Z").min(NON_NEGATIVE),
            $($extra,)*
        ]
    };
}

/// The fields of a coefficient `table { speed: […], value: […] }` whose values have `dim`.
pub fn table_fields(dim: Dimension) -> &'static [FieldSpec] {
    const SPEEDS: FieldSpec = f(
        "speed",
        FieldType::List(Dimension::ANGULAR_RATE),
        Required,
        "rpm",
        "spin speeds, increasing",
    )
    .min(NON_NEGATIVE);
    const STIFFNESS: &[FieldSpec] = &[
        SPEEDS,
        f(
            "value",
            FieldType::List(Dimension::STIFFNESS),
            Required,
            "N/m",
            "the coefficient at each speed",
        ),
    ];
    const DAMPING: &[FieldSpec] = &[
        SPEEDS,
        f(
            "value",
            FieldType::List(Dimension::DAMPING),
            Required,
            "N*s/m",
            "the coefficient at each speed",
        ),
    ];
    if dim == Dimension::DAMPING {
        DAMPING
    } else {
        STIFFNESS
    }
}

const fn coefficient(name: &'static str, dim: Dimension, unit: &'static str, doc: &'static str) -> FieldSpec {
    f(name, FieldType::Coefficient(dim), Optional, unit, doc)
}

pub const BEARING: Schema = Schema {
    kind: "bearing",
    doc: "A spring and dashpot from its node to ground or to a pedestal: isotropic (`k`, `c`), or \
          anisotropic and cross-coupled (`kyy` … `czz`), each coefficient constant or a `table` over speed.",
    fields: support_fields![f(
        "on",
        FieldType::Name(NameKind::Pedestal),
        Optional,
        "",
        "the pedestal carrying it (default: ground)"
    )],
};

pub const PEDESTAL: Schema = Schema {
    kind: "pedestal",
    doc: "A non-rotating mass (bearing housing, pedestal) on its own support to ground; bearings \
          with `on:` connect the shaft to it.",
    fields: support_fields![
        f("mass", Q(Dimension::MASS), Optional, "kg", "mass, the same in Y and Z").min(POSITIVE),
        f(
            "mass_y",
            Q(Dimension::MASS),
            Optional,
            "kg",
            "mass moving in Y (with `mass_z`)"
        )
        .min(POSITIVE),
        f(
            "mass_z",
            Q(Dimension::MASS),
            Optional,
            "kg",
            "mass moving in Z (with `mass_y`)"
        )
        .min(POSITIVE),
    ],
};

pub const COUPLING: Schema = Schema {
    kind: "coupling",
    doc: "A rigid cylinder fixed to its node, carried at each end face by a spring and dashpot to ground.",
    fields: &[
        positive("density", Dimension::DENSITY, "kg/m^3", "density of the body"),
        positive("radius", Dimension::LENGTH, "mm", "radius of the body"),
        positive(
            "length",
            Dimension::LENGTH,
            "mm",
            "axial length; the supports sit at its end faces",
        ),
        non_negative("k", Dimension::STIFFNESS, Required, "N/m", "stiffness at each end face"),
        non_negative(
            "c",
            Dimension::DAMPING,
            FieldDefault::Scalar(0.0),
            "N*s/m",
            "damping at each end face",
        ),
    ],
};

pub const ER_DAMPER: Schema = Schema {
    kind: "er_damper",
    doc: "An electrorheological damper: a non-rotating disk riding on its node in a Bingham fluid.",
    fields: &[
        f(
            "fluid",
            FieldType::Name(NameKind::Fluid),
            Required,
            "",
            "ER fluid between the electrodes",
        ),
        positive(
            "outer_radius",
            Dimension::LENGTH,
            "mm",
            "outer radius R_o of the sheared annulus",
        ),
        non_negative(
            "inner_radius",
            Dimension::LENGTH,
            Required,
            "mm",
            "inner radius R_i of the sheared annulus",
        ),
        positive("gap", Dimension::LENGTH, "mm", "electrode gap h"),
        f("plates", Count, FieldDefault::Count(1), "", "number of damper disks n")
            .min(Incl(1.0))
            .max(Incl(100.0)),
        positive("mass", Dimension::MASS, "g", "moving mass m_ER"),
        non_negative("k", Dimension::STIFFNESS, Required, "N/m", "sealing-pad stiffness k_ER"),
    ],
};

// ── Control ────────────────────────────────────────────────────────────────────────────────────

pub const AMPLIFIER: Schema = Schema {
    kind: "amplifier",
    doc: "The high-voltage amplifier driving an ER damper: tau dV/dt + V = gain * u, 0 <= V <= max_output.",
    fields: &[
        positive("tau", Dimension::TIME, "ms", "time constant tau_A"),
        positive("gain", Dimension::NONE, "", "steady-state voltage gain K_A"),
        positive("max_output", Dimension::VOLTAGE, "V", "output limit V_ER,max"),
    ],
};

pub const SENSOR: Schema = Schema {
    kind: "sensor",
    doc: "Measures the whirl radius r = |Z| at a shaft node.",
    fields: &[non_negative(
        "average",
        Dimension::TIME,
        FieldDefault::Scalar(0.0),
        "ms",
        "moving-average window (0: none)",
    )],
};

const SENSOR_REF: FieldSpec = f(
    "sensor",
    FieldType::Name(NameKind::Sensor),
    Required,
    "",
    "sensor read by the controller",
);
const AMPLIFIER_REF: FieldSpec = f(
    "amplifier",
    FieldType::Name(NameKind::Amplifier),
    Required,
    "",
    "amplifier driven by the controller",
);
const PERIOD: FieldSpec = positive("period", Dimension::TIME, "ms", "sampling period (zero-order hold)");

pub const CONTROLLERS: &[Schema] = &[
    Schema {
        kind: "ai_switching",
        doc: "The paper's Eq. (10): step the voltage, compare averaged whirl, hold 0 or the maximum.",
        fields: &[
            SENSOR_REF,
            AMPLIFIER_REF,
            positive(
                "step",
                Dimension::VOLTAGE,
                "kV",
                "voltage increment Delta V_ER of the trial step",
            ),
            positive(
                "settle",
                Dimension::TIME,
                "s",
                "settling time t_d after a voltage change",
            ),
            PERIOD,
            f(
                "window",
                Q(Dimension::TIME),
                Optional,
                "s",
                "averaging window (default: settle)",
            )
            .min(POSITIVE),
        ],
    },
    Schema {
        kind: "proportional",
        doc: "u = gain * r, limited to 0 ... max_output / amplifier gain.",
        fields: &[
            SENSOR_REF,
            AMPLIFIER_REF,
            non_negative(
                "gain",
                Dimension::VOLTAGE_PER_LENGTH,
                Required,
                "V/m",
                "feedback gain k_P",
            ),
            PERIOD,
        ],
    },
    Schema {
        kind: "pid",
        doc: "u = kp r + ki ∫r dt + kd dr/dt, limited like `proportional`.",
        fields: &[
            SENSOR_REF,
            AMPLIFIER_REF,
            non_negative(
                "kp",
                Dimension::VOLTAGE_PER_LENGTH,
                Required,
                "V/m",
                "proportional gain",
            ),
            non_negative(
                "ki",
                Dimension::VOLTAGE_PER_LENGTH.div(Dimension::TIME),
                FieldDefault::Scalar(0.0),
                "V/(m*s)",
                "integral gain",
            ),
            non_negative(
                "kd",
                Dimension::VOLTAGE_PER_LENGTH.mul(Dimension::TIME),
                FieldDefault::Scalar(0.0),
                "V*s/m",
                "derivative gain",
            ),
            PERIOD,
        ],
    },
    Schema {
        kind: "constant",
        doc: "Holds V_ER at `voltage` through the amplifier, no switching.",
        fields: &[
            AMPLIFIER_REF,
            non_negative(
                "voltage",
                Dimension::VOLTAGE,
                Required,
                "kV",
                "damper voltage V_ER held",
            ),
        ],
    },
    Schema {
        kind: "bang_bang",
        doc: "V_ER = voltages[i] between speeds[i-1] and speeds[i] (the paper's Refs. [3, 7]).",
        fields: &[
            AMPLIFIER_REF,
            f(
                "speeds",
                FieldType::List(Dimension::ANGULAR_RATE),
                Required,
                "rpm",
                "switching spin speeds, increasing",
            ),
            f(
                "voltages",
                FieldType::List(Dimension::VOLTAGE),
                Required,
                "kV",
                "voltage in each speed band (one more than speeds)",
            ),
        ],
    },
];

// ── Studies ────────────────────────────────────────────────────────────────────────────────────

const SPEED: FieldSpec = non_negative(
    "speed",
    Dimension::ANGULAR_RATE,
    FieldDefault::Scalar(0.0),
    "rpm",
    "spin speed",
);
const VOLTAGE: FieldSpec = non_negative(
    "voltage",
    Dimension::VOLTAGE,
    FieldDefault::Scalar(0.0),
    "kV",
    "ER damper voltage V_ER",
);
const VOLTAGES: FieldSpec = f(
    "voltage",
    FieldType::List(Dimension::VOLTAGE),
    FieldDefault::List(&[0.0]),
    "kV",
    "ER damper voltages, one curve each",
)
.min(NON_NEGATIVE);
const COUNT: FieldSpec = f("count", Count, FieldDefault::Count(6), "", "number of modes")
    .min(Incl(1.0))
    .max(Incl(MAX_MODES as f64));
const SPEED_RANGE: FieldSpec = f(
    "speed",
    FieldType::Range(Dimension::ANGULAR_RATE),
    Required,
    "rpm",
    "spin-speed sweep",
)
.min(NON_NEGATIVE);

pub const UNBALANCE_SPEC: &[FieldSpec] = &[
    f(
        "at",
        FieldType::Place,
        Required,
        "",
        "where the unbalance mass sits (a disk, or a node)",
    ),
    positive("mass", Dimension::MASS, "g", "unbalance mass"),
    positive("radius", Dimension::LENGTH, "mm", "radius of the unbalance mass"),
];

const TIME_STEP: FieldSpec = f(
    "time_step",
    Q(Dimension::TIME),
    FieldDefault::Scalar(1.4e-4),
    "ms",
    "largest integrator step (a whole fraction of the controller's period)",
)
.min(POSITIVE);

/// How a response's amplitude is plotted (figures only).
const AMPLITUDE_SCALE: FieldSpec = f(
    "amplitude_scale",
    FieldType::Choice(&["log", "linear"]),
    FieldDefault::Choice("log"),
    "",
    "amplitude axis of the figure: logarithmic or linear",
);
/// The part of a run a figure shows.
const PLOT_FROM: FieldSpec = non_negative(
    "plot_from",
    Dimension::TIME,
    Optional,
    "s",
    "start of the time span the figure shows (default: the run's; a `simulate` with a `start`: a little before it)",
);
const PLOT_TO: FieldSpec = non_negative(
    "plot_to",
    Dimension::TIME,
    Optional,
    "s",
    "end of the time span the figure shows (default: the run's end)",
);

pub const STUDIES: &[Schema] = &[
    Schema {
        kind: "modes",
        doc: "Natural frequencies, damping and mode shapes at one speed.",
        fields: &[SPEED, VOLTAGE, COUNT],
    },
    Schema {
        kind: "campbell",
        doc: "Frequencies versus spin speed, modes tracked, critical speeds found.",
        fields: &[
            SPEED_RANGE,
            COUNT,
            VOLTAGE,
            f(
                "harmonics",
                FieldType::List(Dimension::NONE),
                FieldDefault::List(&[1.0]),
                "",
                "excitation orders drawn (1: synchronous)",
            )
            .min(POSITIVE),
            f(
                "frequency_axis",
                FieldType::List(Dimension::ANGULAR_RATE),
                Optional,
                "Hz",
                "the diagram's frequency axis [low, high] (default: from the branches)",
            )
            .min(NON_NEGATIVE),
            f(
                "color_by",
                FieldType::Choice(&["mode", "log_dec"]),
                FieldDefault::Choice("mode"),
                "",
                "the diagram's branch colours: one per mode, or by logarithmic decrement",
            ),
        ],
    },
    Schema {
        kind: "frf",
        doc: "Receptance from a force at `input` to the displacement at `output`, at a fixed spin speed.",
        fields: &[
            f("input", FieldType::Place, Required, "", "where the force acts"),
            f(
                "output",
                FieldType::Place,
                Required,
                "",
                "where the displacement is read (sensor or node)",
            ),
            f(
                "frequency",
                FieldType::Range(Dimension::ANGULAR_RATE),
                Required,
                "Hz",
                "excitation frequencies",
            )
            .min(NON_NEGATIVE),
            SPEED,
            VOLTAGE,
            AMPLITUDE_SCALE,
        ],
    },
    Schema {
        kind: "unbalance",
        doc: "Steady synchronous unbalance response over a speed sweep, one curve per voltage.",
        fields: &[
            UNBALANCE_SPEC[0],
            UNBALANCE_SPEC[1],
            UNBALANCE_SPEC[2],
            SPEED_RANGE,
            f(
                "output",
                FieldType::Place,
                Required,
                "",
                "where the whirl is read (sensor or node)",
            ),
            VOLTAGES,
            AMPLITUDE_SCALE,
        ],
    },
    Schema {
        kind: "impulse",
        doc: "Free decay after an impact at rest, one run per voltage.",
        fields: &[
            f("at", FieldType::Place, Required, "", "where the impact acts"),
            positive("impulse", Dimension::IMPULSE, "N*s", "impulse of the impact"),
            VOLTAGES,
            positive("duration", Dimension::TIME, "s", "simulated time"),
            f(
                "output",
                FieldType::Place,
                Optional,
                "",
                "where the response is read (default: the first sensor)",
            ),
            TIME_STEP,
            PLOT_FROM,
            PLOT_TO,
        ],
    },
    Schema {
        kind: "simulate",
        doc: "Closed-loop time simulation at a spin speed.",
        fields: &[
            non_negative("speed", Dimension::ANGULAR_RATE, Required, "rpm", "spin speed"),
            f(
                "controller",
                FieldType::Name(NameKind::Controller),
                Optional,
                "",
                "controller in the loop (default: none, V_ER = 0)",
            ),
            positive("duration", Dimension::TIME, "s", "simulated time"),
            f(
                "unbalance",
                FieldType::Record(UNBALANCE_SPEC),
                Optional,
                "",
                "unbalance `{ at, mass, radius }`",
            ),
            f(
                "output",
                FieldType::Place,
                Optional,
                "",
                "where the whirl is read (default: the controller's sensor)",
            ),
            f(
                "frame",
                FieldType::Choice(&["rotating", "fixed"]),
                FieldDefault::Choice("rotating"),
                "",
                "frame of the equations",
            ),
            non_negative(
                "start",
                Dimension::TIME,
                FieldDefault::Scalar(0.0),
                "s",
                "time the controller is switched on (u = 0 before)",
            ),
            f(
                "window",
                Q(Dimension::TIME),
                FieldDefault::Scalar(0.14),
                "s",
                "averaging window of the summary's mean whirl radii",
            )
            .min(POSITIVE),
            f(
                "initial",
                FieldType::Choice(&["steady", "rest"]),
                FieldDefault::Choice("steady"),
                "",
                "initial state: the steady unbalance response at 0 V, or rest",
            ),
            TIME_STEP,
            PLOT_FROM,
            PLOT_TO,
        ],
    },
    Schema {
        kind: "convergence",
        doc: "Lowest natural frequencies as a mesh field varies (the paper's Tables 1 and 2).",
        fields: &[
            f(
                "vary",
                FieldType::Path,
                Required,
                "",
                "mesh field varied, `element.field` (e.g. `plate.elements`)",
            ),
            f("values", FieldType::CountList, Required, "", "values tried"),
            f("count", Count, FieldDefault::Count(3), "", "number of modes")
                .min(Incl(1.0))
                .max(Incl(MAX_MODES as f64)),
            SPEED,
        ],
    },
];

/// The schema of an element kind keyword.
pub fn element(kind: crate::syntax::ast::ElementKind) -> &'static Schema {
    use crate::syntax::ast::ElementKind::*;
    match kind {
        Disk => &DISK,
        FlexibleDisk => &FLEXIBLE_DISK,
        Bearing => &BEARING,
        Coupling => &COUPLING,
        ErDamper => &ER_DAMPER,
        Pedestal => &PEDESTAL,
    }
}

/// Every schema, in the order docs/language.md lists them.
pub fn all() -> Vec<&'static Schema> {
    let mut out: Vec<&'static Schema> = vec![
        &MATERIAL,
        &FLUID,
        &SHAFT,
        &DISK,
        &FLEXIBLE_DISK,
        &BEARING,
        &PEDESTAL,
        &COUPLING,
        &ER_DAMPER,
        &AMPLIFIER,
        &SENSOR,
    ];
    out.extend(CONTROLLERS.iter());
    out.extend(STUDIES.iter());
    out
}
