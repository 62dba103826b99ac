//! The one-screen summary `rotor check` prints for a clean model.

use std::fmt::Write;

use crate::model::{ControlLaw, Model, Rotor};

pub fn summary(file: &str, model: &Model, warnings: usize) -> String {
    let mut out = String::new();
    let note = match warnings {
        0 => String::new(),
        1 => " (1 warning)".to_string(),
        n => format!(" ({n} warnings)"),
    };
    let _ = writeln!(out, "{file}: ok{note}");
    for r in &model.rotors {
        rotor(&mut out, r);
    }
    if !model.studies.is_empty() {
        let _ = writeln!(out, "  {}:", count(model.studies.len(), "study", "studies"));
    }
    let width = model.studies.iter().map(|s| s.name.len()).max().unwrap_or(0);
    for s in &model.studies {
        let _ = writeln!(out, "    {:width$}  {} of {}", s.name, s.kind().keyword(), s.rotor);
    }
    out
}

fn rotor(out: &mut String, r: &Rotor) {
    let named = r.nodes.iter().filter(|n| n.name.is_some()).count();
    let _ = writeln!(
        out,
        "  rotor {}: {} named nodes, {} FE nodes, {} complex DOFs, length {} mm",
        r.name,
        named,
        r.nodes.len(),
        r.dof_count(),
        crate::number::sig(
            1e3 * (r.nodes.last().map_or(0.0, |n| n.x) - r.nodes.first().map_or(0.0, |n| n.x)),
            6
        )
    );
    let mut elements = vec![format!("{} shaft", r.shaft.len())];
    let mut add = |n: usize, what: &str| {
        if n > 0 {
            elements.push(format!("{n} {what}"));
        }
    };
    add(r.disks.len(), "disk");
    let radial: u32 = r.flexible_disks.iter().map(|d| d.elements).sum();
    add(r.flexible_disks.len(), &format!("flexible_disk ({radial} radial)"));
    add(r.bearings.len(), "bearing");
    add(r.pedestals.len(), "pedestal");
    add(r.couplings.len(), "coupling");
    add(r.er_dampers.len(), "er_damper");
    let _ = writeln!(out, "    elements: {}", elements.join(", "));
    if r.amplifiers.is_empty() && r.sensors.is_empty() && r.controllers.is_empty() {
        return;
    }
    let kinds: Vec<&str> = r.controllers.iter().map(|c| law_name(&c.law)).collect();
    let _ = writeln!(
        out,
        "    control: {}, {}, {}{}",
        count(r.amplifiers.len(), "amplifier", "amplifiers"),
        count(r.sensors.len(), "sensor", "sensors"),
        count(r.controllers.len(), "controller", "controllers"),
        if kinds.is_empty() {
            String::new()
        } else {
            format!(" ({})", kinds.join(", "))
        }
    );
}

/// `1 sensor`, `3 controllers`.
fn count(n: usize, one: &str, many: &str) -> String {
    if n == 1 {
        format!("1 {one}")
    } else {
        format!("{n} {many}")
    }
}

fn law_name(law: &ControlLaw) -> &'static str {
    match law {
        ControlLaw::AiSwitching { .. } => "ai_switching",
        ControlLaw::Proportional { .. } => "proportional",
        ControlLaw::Pid { .. } => "pid",
        ControlLaw::Constant { .. } => "constant",
        ControlLaw::BangBang { .. } => "bang_bang",
    }
}
