//! The one registry of stable diagnostic codes. A code never changes meaning once released;
//! `docs/diagnostics.md` has an entry for each, and `tests/fixtures/broken/` a file producing it.

macro_rules! codes {
    ($($variant:ident = $code:literal, $summary:literal;)*) => {
        /// A stable diagnostic code such as `rotor::unit::mismatch`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Code { $($variant),* }

        impl Code {
            /// Every code, in registry order.
            pub const ALL: &'static [Code] = &[$(Code::$variant),*];

            pub fn as_str(self) -> &'static str {
                match self { $(Code::$variant => $code),* }
            }

            /// A syntax error: the tree is incomplete, so names and types are not checked.
            pub fn is_syntax(self) -> bool {
                self.as_str().starts_with("rotor::syntax::")
            }

            /// One line saying what the code is about (the heading in docs/diagnostics.md).
            pub fn summary(self) -> &'static str {
                match self { $(Code::$variant => $summary),* }
            }
        }
    };
}

codes! {
    IoRead = "rotor::io::read", "a file could not be read";
    IoNotUtf8 = "rotor::io::not_utf8", "a file is not UTF-8 text";
    IoWrite = "rotor::io::write", "a file or stdout could not be written";
    SyntaxUnexpected = "rotor::syntax::unexpected", "the text does not follow the grammar";
    SyntaxUnterminatedComment = "rotor::syntax::unterminated_comment", "a `/*` comment is never closed";
    SyntaxUnterminatedString = "rotor::syntax::unterminated_string", "a `\"` string is never closed";
    SyntaxTooDeep = "rotor::syntax::too_deep", "expressions or values nest too deeply";
    SyntaxBadNumber = "rotor::syntax::bad_number", "a number is out of range";
    ModelEmpty = "rotor::model::empty", "a file declares nothing";
    NameUnknown = "rotor::name::unknown", "a name is not declared";
    NameDuplicate = "rotor::name::duplicate", "a name is declared twice in one scope";
    NameWrongKind = "rotor::name::wrong_kind", "a name refers to the wrong kind of thing";
    NameUnknownKind = "rotor::name::unknown_kind", "an unknown controller or study kind";
    NameRemoveUnknown = "rotor::name::remove_unknown", "`remove` names something the base rotor does not have";
    NameCycle = "rotor::name::cycle", "parameters or variants that depend on themselves";
    VariantsTooLarge = "rotor::variant::too_large", "variants that expand to more statements than rotor checks";
    NameTooDeep = "rotor::name::too_deep", "parameters, materials or fluids that refer through too many others";
    ImportMissing = "rotor::import::missing", "an imported file or stdlib module does not exist";
    ImportUnknownItem = "rotor::import::unknown_item", "an imported file does not declare the named item";
    ImportCycle = "rotor::import::cycle", "files that import each other";
    ImportRefused = "rotor::import::refused", "an import from outside the model's folder, of something not a regular file, or too large";
    UnitUnknown = "rotor::unit::unknown", "an unknown unit";
    UnitMismatch = "rotor::unit::mismatch", "a value has the wrong dimension for its field";
    UnitIncompatible = "rotor::unit::incompatible", "adding or subtracting values of different dimensions";
    UnitNonIntegerPower = "rotor::unit::non_integer_power", "a dimensioned value raised to a non-integer power";
    UnitDimensionedExponent = "rotor::unit::dimensioned_exponent", "an exponent that carries a unit";
    UnitBadExponent = "rotor::unit::bad_exponent", "a unit raised to a non-integer power";
    ValueNotFinite = "rotor::value::not_finite", "an expression evaluates to infinity or NaN";
    ValueWrongType = "rotor::value::wrong_type", "a field holds the wrong sort of value";
    ValueNotInteger = "rotor::value::not_integer", "a count or node number that is not a whole number";
    ValueBadTable = "rotor::value::bad_table", "a coefficient table with unequal lengths, too few points or speeds not increasing";
    FieldUnknown = "rotor::field::unknown", "a field the declaration does not have";
    FieldMissing = "rotor::field::missing", "a required field is missing";
    FieldDuplicate = "rotor::field::duplicate", "a field given twice";
    FieldOutOfBounds = "rotor::field::out_of_bounds", "a value outside its physical or practical bounds";
    FieldConflict = "rotor::field::conflict", "fields that cannot be given together";
    TopologyNoShaft = "rotor::topology::no_shaft", "a rotor with no shaft segment";
    TopologySamePosition = "rotor::topology::same_position", "two nodes at the same axial position";
    TopologyZeroLength = "rotor::topology::zero_length", "a shaft segment of zero length";
    TopologyBackwards = "rotor::topology::backwards", "a shaft segment from a larger to a smaller position";
    TopologyOverlap = "rotor::topology::overlap", "shaft segments that overlap";
    TopologyGap = "rotor::topology::gap", "shaft segments that leave a gap";
    TopologyOffShaft = "rotor::topology::off_shaft", "an element at a node that is not on the shaft";
    TopologyInsideSegment = "rotor::topology::inside_segment", "a node inside a shaft segment but not on its mesh";
    TopologyNodeNumber = "rotor::topology::node_number", "`node(N)` beyond the rotor's FE nodes";
    TopologyTooLarge = "rotor::topology::too_large", "a mesh larger than rotor handles";
    TopologyUnsupported = "rotor::topology::unsupported", "a rotor with no support (warning)";
    TopologyShared = "rotor::topology::shared_node", "two elements that cannot share a node";
    SupportNotPassive = "rotor::support::not_passive", "a support whose damping (or a pedestal's stiffness) would feed energy in";
    ControlNotErDamper = "rotor::control::not_er_damper", "an amplifier that drives something other than an ER damper";
    FrameRotatingGeneral = "rotor::frame::rotating_general", "the rotating frame (`rotor matrices`, a `simulate` study) asked of a rotor with an anisotropic, cross-coupled, tabulated or pedestal support";
    StudyFailed = "rotor::study::failed", "a study that checked could not run (a numerical failure or a model the analysis cannot take)";
    StudyRange = "rotor::study::range", "a range with a bad step, direction or size";
    StudyNone = "rotor::study::none", "`rotor run` on a file that declares no study (warning)";
    StudyCountCapped = "rotor::study::count_capped", "a study asked for more modes than the rotor has (warning)";
    StudyCoarseMesh = "rotor::study::coarse_mesh", "a shaft segment's default mesh is too coarse for the modes a study computes (warning)";
    StudyUnstable = "rotor::study::unstable", "a mode or Campbell branch the study computed has a negative log decrement (warning)";
    StudyBudget = "rotor::study::budget", "a study whose work or output would pass rotor's budgets";
    OutputTooLarge = "rotor::output::too_large", "`rotor matrices` of a rotor whose matrices would pass the output budget";
    StudyOutsideTable = "rotor::study::outside_table", "a study runs at speeds beyond a coefficient table (warning)";
    FmtUnformatted = "rotor::fmt::unformatted", "a file not in the canonical layout (`rotor fmt --check`)";
}
