//! The checked model of the shipped examples: numbering, meshing, SI values, the summary.

use crate::common::{assert_clean, compile, compile_repo};

/// The paper numbers FE nodes by axial position from the free end: 14 nodes, the damper at
/// node 2, the sensor at node 4, the disk at node 8, the bearings at 3 and 13 (test-rig.md).
#[test]
fn test_rig_numbering_matches_the_paper() {
    let c = compile_repo("models/test_rig.rotor");
    assert_clean(&c);
    let model = c.model.expect("model");
    let rig = model.rotor("test_rig").expect("test_rig");
    assert_eq!(rig.nodes.len(), 14);
    assert_eq!(rig.shaft.len(), 13);
    assert_eq!(rig.er_dampers[0].node, 2);
    assert_eq!(rig.bearings.iter().map(|b| b.node).collect::<Vec<_>>(), vec![3, 13]);
    assert_eq!(rig.sensors[0].node, 4);
    assert_eq!(rig.flexible_disks[0].node, 8);
    assert_eq!(rig.couplings[0].node, 14);
    // Node 5 is the first of three equal steps from 95.5 mm to 175 mm: 95.5 + 79.5/4 = 115.375 mm.
    assert!((rig.node_x(5) - 0.115375).abs() < 1e-12);
    // 2 complex DOF per FE node + 2 per radial disk element.
    assert_eq!(rig.dof_count(), 2 * 14 + 2 * 2);
}

/// SI inside: every value of the rig converted by hand from the paper's units.
#[test]
fn test_rig_values_are_si() {
    let model = compile_repo("models/test_rig.rotor").model.expect("model");
    let rig = model.rotor("test_rig").expect("test_rig");
    let steel = &rig.shaft[0].material;
    assert_eq!((steel.e, steel.nu, steel.rho), (2.060e11, 0.3, 7800.0));
    assert!((rig.shaft[0].outer_diameter - 0.006).abs() < 1e-15);
    let er = &rig.er_dampers[0];
    assert!((er.mass - 0.0488).abs() < 1e-15);
    // 1 kV/mm = 1e6 V/m.
    assert!((er.fluid.field_ref - 1e6).abs() < 1e-6);
    // The yield law at 1.5 kV over 1 mm: 594.5 * 1.5^1.517 Pa = 1100.4 Pa (test-rig.md: ~1100 Pa).
    let tau = er.fluid.yield_stress(1500.0 / 0.001);
    assert!((tau - 594.5 * 1.5f64.powf(1.517)).abs() < 1e-9 && (tau - 1100.0).abs() < 5.0);
    let amp = &rig.amplifiers[0];
    assert_eq!((amp.tau, amp.gain, amp.max_output), (0.025, 1000.0, 3500.0));
    let fig8 = model.studies.iter().find(|s| s.name == "fig8").expect("fig8");
    let rotor::model::Settings::Campbell(fig8) = &fig8.settings else {
        panic!("fig8 is a campbell study")
    };
    let speed = &fig8.speed;
    // 10000 rpm = 10000 * 2π/60 rad/s; 101 points from 0 in steps of 100 rpm.
    assert!((speed.stop - 10000.0 * std::f64::consts::TAU / 60.0).abs() < 1e-9);
    assert_eq!(speed.len(), 101);
}

/// The variant is the rig with the damper swapped for a third bearing at node 2.
#[test]
fn damper_as_bearing_replaces_the_damper() {
    let c = compile_repo("models/damper_as_bearing.rotor");
    assert_clean(&c);
    let model = c.model.expect("model");
    let v = model.rotor("damper_as_bearing").expect("variant");
    assert!(v.er_dampers.is_empty() && v.amplifiers.is_empty() && v.controllers.is_empty());
    assert_eq!(
        v.bearings.iter().map(|b| (b.name.as_str(), b.node)).collect::<Vec<_>>(),
        vec![("left", 3), ("right", 13), ("third", 2)]
    );
}

#[test]
fn summaries_of_the_shipped_models() {
    for path in ["models/test_rig.rotor", "models/damper_as_bearing.rotor"] {
        let c = compile_repo(path);
        let model = c.model.as_ref().expect("model");
        let text = rotor::report::summary::summary(path, model, c.diagnostics.len());
        insta::assert_snapshot!(path.replace(['/', '.'], "_"), text);
    }
}

/// `--emit model` output is deterministic JSON with SI values.
#[test]
fn model_json_is_stable() {
    let c = compile_repo("models/test_rig.rotor");
    let json = serde_json::to_string_pretty(c.model.as_ref().expect("model")).expect("json");
    let again = serde_json::to_string_pretty(compile_repo("models/test_rig.rotor").model.as_ref().expect("model"))
        .expect("json");
    assert_eq!(json, again);
    let v: serde_json::Value = serde_json::from_str(&json).expect("parses");
    assert_eq!(v["rotors"][0]["nodes"][7]["x"], serde_json::json!(0.175));
    assert_eq!(
        v["rotors"][0]["flexible_disks"][0]["clamp_radius"],
        serde_json::json!(0.045)
    );
}

/// Variants: removal, replacement in place, additions; a chain of variants.
#[test]
fn variants_remove_replace_and_add() {
    let c = compile(
        "use std::materials::steel
         rotor a {
             node l at 0 mm
             node r at 1 m
             shaft l -> r { diameter: 20 mm, material: steel, elements: 4 }
             bearing b1 at l { k: 1e6 N/m }
             bearing b2 at r { k: 1e6 N/m }
         }
         rotor b = a with { bearing b1 at l { k: 2e6 N/m } }
         rotor c = b with { remove b2; disk d at node(3) { mass: 1 kg, ip: 0.1 kg*m^2, id: 0.05 kg*m^2 } }",
    );
    assert_clean(&c);
    let m = c.model.expect("model");
    let b = m.rotor("b").expect("b");
    assert_eq!(
        b.bearings[0].support,
        rotor::model::Support::Isotropic { k: 2e6, c: 0.0 }
    );
    let c_rotor = m.rotor("c").expect("c");
    assert_eq!(c_rotor.bearings.len(), 1);
    assert_eq!(c_rotor.disks[0].node, 3);
    assert!((c_rotor.node_x(3) - 0.5).abs() < 1e-12);
}

/// A rigid disk from geometry: m = ρπ(r_o² − r_i²)h, I_p = m(r_o² + r_i²)/2, I_d = I_p/2 + m h²/12.
#[test]
fn geometric_disk_inertias() {
    let c = compile(
        "use std::materials::steel
         rotor a {
             node l at 0 mm
             node r at 500 mm
             shaft l -> r { diameter: 20 mm, material: steel }
             bearing b at l { k: 1e6 N/m }
             disk d at r { inner_radius: 10 mm, outer_radius: 140 mm, thickness: 70 mm, material: steel }
         }",
    );
    assert_clean(&c);
    let d = &c.model.expect("model").rotors[0].disks[0];
    let (ri, ro, h, rho) = (0.01f64, 0.14f64, 0.07f64, 7800.0);
    let m = rho * std::f64::consts::PI * (ro * ro - ri * ri) * h;
    assert!((d.mass - m).abs() < 1e-12 * m);
    assert!((d.ip - m * (ro * ro + ri * ri) / 2.0).abs() < 1e-12);
    assert!((d.id - (m * (ro * ro + ri * ri) / 4.0 + m * h * h / 12.0)).abs() < 1e-12);
}
