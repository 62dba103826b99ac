//! Checking: field schemas, dimensions and bounds, topology; the output is the SI [`Model`].
//! The checker keeps going after an error wherever that is safe, so one run reports many.

pub mod budget;
mod control;
mod elements;
mod eval;
mod fields;
pub mod fields_doc;
mod materials;
mod rotor;
pub mod schema;
mod study;
mod supports;
mod topology;

use std::collections::BTreeMap;

use crate::diagnostics::{Code, Diagnostic, Diagnostics};
use crate::model::{Fluid, Material, Model, Rotor};
use crate::resolve::{self, ItemKind, ItemRef, Program};
use crate::syntax::ast::{Ident, Item};
use crate::units::Quantity;

pub use eval::{eval, Env};

/// State shared by the checks of one program: checked materials and fluids, each done once.
pub struct Ctx<'p> {
    pub program: &'p Program,
    pub diags: &'p Diagnostics,
    materials: BTreeMap<ItemRef, Option<Material>>,
    fluids: BTreeMap<ItemRef, Option<Fluid>>,
    /// Materials and fluids whose fields are being checked: a reference to one is a cycle.
    checking: Vec<ItemRef>,
    /// How many parameters, materials and fluids are being evaluated, one inside the other.
    depth: usize,
    /// FE nodes of the rotors meshed so far (every variant is a whole rotor).
    fe_nodes: usize,
}

/// References may lead through at most this many parameters, materials and fluids, each
/// evaluated inside the one that names it: a chain of 10,000 would exhaust the stack.
pub const MAX_REFERENCE_DEPTH: usize = 64;

/// The diagnostic for a reference one level too deep.
fn too_deep(name: &Ident) -> Diagnostic {
    Diagnostic::error(
        Code::NameTooDeep,
        format!(
            "`{}` is reached through more than {MAX_REFERENCE_DEPTH} references",
            name.name
        ),
    )
    .at(name.span, "one reference too many")
    .help(format!(
        "parameters, materials and fluids may refer to one another at most {MAX_REFERENCE_DEPTH} deep; \
         give a value in the chain as a number"
    ))
}

/// Check the root file of `program`: every rotor (variants expanded) and every study.
pub fn check(program: &Program, diags: &Diagnostics) -> Model {
    let mut ctx = Ctx {
        program,
        diags,
        materials: BTreeMap::new(),
        fluids: BTreeMap::new(),
        checking: Vec::new(),
        depth: 0,
        fe_nodes: 0,
    };
    program.check_imports(ctx.diags);
    let root = program.root();
    let mut expander = resolve::Expander::new(program);
    let mut rotors = Vec::new();
    for (index, item) in root.ast.items.iter().enumerate() {
        let r = ItemRef { unit: 0, item: index };
        match item {
            Item::Rotor(_) | Item::Variant(_) => {
                if let Some(source) = expander.expand(r, ctx.diags) {
                    rotors.extend(rotor::check_rotor(&mut ctx, &source));
                }
            }
            Item::Material(_) => {
                ctx.material_at(r);
            }
            Item::Fluid(_) => {
                ctx.fluid_at(r);
            }
            // An imported material or fluid is checked even if nothing uses it: a `use` of a
            // broken one is an error where it is declared, not only once a rotor names it.
            Item::Use(u) => match program.lookup(0, &u.binding().name) {
                Some(r) if r.unit != 0 && program.kind(r) == ItemKind::Material => drop(ctx.material_at(r)),
                Some(r) if r.unit != 0 && program.kind(r) == ItemKind::Fluid => drop(ctx.fluid_at(r)),
                _ => {}
            },
            Item::Study(_) => {}
        }
    }
    rotors.extend(imported_rotors(&mut ctx, &mut expander, &rotors));
    let places = study::Places::new(&rotors);
    let studies = root
        .ast
        .items
        .iter()
        .filter_map(|item| match item {
            Item::Study(s) => study::check_study(&mut ctx, s, &rotors, &places),
            _ => None,
        })
        .collect();
    if root.ast.items.is_empty() && !ctx.diags.has_errors() {
        ctx.diags.push(
            Diagnostic::warning(Code::ModelEmpty, "this file declares nothing")
                .help("a model file declares materials, rotors and studies; see models/test_rig.rotor"),
        );
    }
    Model { rotors, studies }
}

/// Rotors that studies of the root file name through a `use`: checked here, under the name the
/// root file knows them by.
fn imported_rotors<'p>(ctx: &mut Ctx<'p>, expander: &mut resolve::Expander<'p>, local: &[Rotor]) -> Vec<Rotor> {
    let program = ctx.program;
    let mut out: Vec<Rotor> = Vec::new();
    for item in &program.root().ast.items {
        let Item::Study(s) = item else { continue };
        let name = &s.rotor.name;
        let Some(r) = program.lookup(0, name) else { continue };
        let known = local.iter().chain(&out).any(|x| &x.name == name);
        if r.unit == 0 || known || program.kind(r) != ItemKind::Rotor {
            continue;
        }
        if let Some(mut source) = expander.expand(r, ctx.diags) {
            source.name.name = name.clone();
            out.extend(rotor::check_rotor(ctx, &source));
        }
    }
    out
}

impl Ctx<'_> {
    /// Count a rotor's `nodes` FE nodes against [`topology::MAX_MODEL_FE_NODES`]; past it,
    /// diagnose at `name` and return `false`.
    /// Once past, every later rotor is refused too, with no more diagnostics.
    pub fn room_for_mesh(&mut self, nodes: usize, name: &Ident) -> bool {
        if self.fe_nodes > topology::MAX_MODEL_FE_NODES {
            return false;
        }
        self.fe_nodes += nodes;
        if self.fe_nodes <= topology::MAX_MODEL_FE_NODES {
            return true;
        }
        self.diags.push(
            Diagnostic::error(
                Code::TopologyTooLarge,
                format!("the rotors of this file would have {} FE nodes together", self.fe_nodes),
            )
            .at(name.span, "the budget is passed with this rotor")
            .help(format!(
                "rotor checks at most {} FE nodes in all the rotors and variants of a file (each variant is a \
                 whole rotor): use fewer `elements`, or fewer variants of a fine mesh",
                topology::MAX_MODEL_FE_NODES
            )),
        );
        false
    }

    /// The material `ident` names in file `unit`.
    pub fn material(&mut self, unit: usize, ident: &Ident) -> Option<Material> {
        let r = self.program.expect(unit, ident, ItemKind::Material, self.diags)?;
        self.material_at(r)
    }

    pub fn fluid(&mut self, unit: usize, ident: &Ident) -> Option<Fluid> {
        let r = self.program.expect(unit, ident, ItemKind::Fluid, self.diags)?;
        self.fluid_at(r)
    }

    fn material_at(&mut self, r: ItemRef) -> Option<Material> {
        if let Some(done) = self.materials.get(&r) {
            return done.clone();
        }
        self.checking.push(r);
        self.depth += 1;
        let m = materials::material(self, r);
        self.depth -= 1;
        self.checking.pop();
        self.materials.insert(r, m.clone());
        m
    }

    fn fluid_at(&mut self, r: ItemRef) -> Option<Fluid> {
        if let Some(done) = self.fluids.get(&r) {
            return done.clone();
        }
        self.checking.push(r);
        self.depth += 1;
        let f = materials::fluid(self, r);
        self.depth -= 1;
        self.checking.pop();
        self.fluids.insert(r, f.clone());
        f
    }

    /// The value of `name.field` for a material or fluid visible in file `unit`, or `None` when
    /// `name` is not one (the caller reports that).
    fn item_field(&mut self, unit: usize, path: &[Ident]) -> Option<Option<Quantity>> {
        let r = self.program.lookup(unit, &path[0].name)?;
        let kind = self.program.kind(r);
        let done = self.materials.contains_key(&r) || self.fluids.contains_key(&r);
        if !done && self.depth >= MAX_REFERENCE_DEPTH {
            self.diags.push(too_deep(&path[0]));
            return Some(None);
        }
        if self.checking.contains(&r) {
            self.diags.push(
                Diagnostic::error(
                    Code::NameCycle,
                    format!("{} `{}` depends on itself", kind.word(), path[0].name),
                )
                .at(path[0].span, "used while it is being checked")
                .help("give the field a value that does not refer back to its own declaration"),
            );
            return Some(None);
        }
        let (schema, values): (&schema::Schema, Option<Vec<f64>>) = match kind {
            ItemKind::Material => (&schema::MATERIAL, self.material_at(r).map(|m| vec![m.e, m.nu, m.rho])),
            ItemKind::Fluid => (
                &schema::FLUID,
                self.fluid_at(r).map(|f| vec![f.alpha, f.beta, f.field_ref, f.eta]),
            ),
            _ => {
                self.diags.push(
                    Diagnostic::error(
                        Code::NameWrongKind,
                        format!("`{}` is a {}, not a value", path[0].name, kind.word()),
                    )
                    .at(path[0].span, "not a value")
                    .help("expressions may refer to `let` parameters and to fields of materials and fluids"),
                );
                return Some(None);
            }
        };
        let Some(field) = path.get(1) else {
            self.diags.push(
                Diagnostic::error(
                    Code::ValueWrongType,
                    format!("`{}` is a {}, not a value", path[0].name, kind.word()),
                )
                .at(path[0].span, "select a field")
                .help(format!(
                    "write `{}.{}`, for example",
                    path[0].name, schema.fields[0].name
                )),
            );
            return Some(None);
        };
        let Some(index) = schema.fields.iter().position(|f| f.name == field.name) else {
            self.diags.push(
                Diagnostic::error(
                    Code::FieldUnknown,
                    format!("{} `{}` has no field `{}`", kind.word(), path[0].name, field.name),
                )
                .at(field.span, "unknown field")
                .help(format!(
                    "the fields are: {}",
                    schema.fields.iter().map(|f| f.name).collect::<Vec<_>>().join(", ")
                )),
            );
            return Some(None);
        };
        if let Some(extra) = path.get(2) {
            self.diags.push(
                Diagnostic::error(
                    Code::ValueWrongType,
                    format!("`{}.{}` is a number and has no fields", path[0].name, field.name),
                )
                .at(extra.span, "nothing to select")
                .help("remove the last `.` part"),
            );
            return Some(None);
        }
        let dim = match schema.fields[index].ty {
            schema::FieldType::Quantity(d) => d,
            _ => crate::units::Dimension::NONE,
        };
        Some(values.map(|v| Quantity::new(v[index], dim)))
    }
}

/// Expressions at file level (inside `material` and `fluid`): fields of other materials only.
struct FileEnv<'c, 'p> {
    ctx: &'c mut Ctx<'p>,
    unit: usize,
}

impl Env for FileEnv<'_, '_> {
    fn path(&mut self, path: &[Ident], diags: &Diagnostics) -> Option<Quantity> {
        // Diagnostics of the referenced item go to the shared list; this one's to `diags`.
        match self.ctx.item_field(self.unit, path) {
            Some(v) => v,
            None => {
                let names = self.ctx.program.units[self.unit].names.keys().map(String::as_str);
                diags.push(eval::unknown_name(
                    &path[0],
                    "name",
                    names,
                    "only fields of materials and fluids can be used here",
                ));
                None
            }
        }
    }
}
