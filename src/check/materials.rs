//! `material` and `fluid` declarations → SI records.

use super::fields::check_record;
use super::schema::{FLUID, MATERIAL};
use super::{Ctx, FileEnv};
use crate::model::{Fluid, Material};
use crate::resolve::ItemRef;
use crate::syntax::ast::{Item, RecordDecl};

fn decl(ctx: &Ctx, r: ItemRef) -> RecordDecl {
    match ctx.program.item(r) {
        Item::Material(d) | Item::Fluid(d) => d.clone(),
        _ => unreachable!("looked up as a material or fluid"),
    }
}

pub fn material(ctx: &mut Ctx, r: ItemRef) -> Option<Material> {
    let d = decl(ctx, r);
    let diags = ctx.diags;
    let fields = check_record(
        &d.record,
        MATERIAL.fields,
        "material",
        &mut FileEnv { ctx, unit: r.unit },
        diags,
    );
    let f = fields?;
    Some(Material {
        name: d.name.name,
        e: f.scalar("E")?,
        nu: f.scalar("nu")?,
        rho: f.scalar("rho")?,
    })
}

pub fn fluid(ctx: &mut Ctx, r: ItemRef) -> Option<Fluid> {
    let d = decl(ctx, r);
    let diags = ctx.diags;
    let fields = check_record(
        &d.record,
        FLUID.fields,
        "fluid",
        &mut FileEnv { ctx, unit: r.unit },
        diags,
    );
    let f = fields?;
    Some(Fluid {
        name: d.name.name,
        alpha: f.scalar("alpha")?,
        beta: f.scalar("beta")?,
        field_ref: f.scalar("field_ref")?,
        eta: f.scalar("eta")?,
    })
}
