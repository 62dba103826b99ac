//! The rotor of ROSS's published timings, so benchmark figures compare like for like (issue #9):
//! a 1.5 m solid shaft, d = 50 mm, E = 2.11e11 Pa, G = 8.12e10 Pa (ν = E/2G − 1), ρ = 7810 kg/m³,
//! in N equal Timoshenko elements; rigid disks (outer diameter 0.28 m, bore 0.05 m, width 0.07 m,
//! the same steel) at FE stations round(N/3) and round(2N/3) counted from 0; bearings k = 1e6 N/m,
//! c = 2e3 N·s/m at both ends. Shared by the benches and the tests (`#[path]`), one text.

/// The model text with `n` shaft elements (n ≥ 3), rotor `ross`; its stations are named
/// `a`, `d1`, `d2`, `b` (d1, d2 the disks' nodes, FE nodes `1 + d1_station()` and
/// `1 + d2_station()`).
pub fn ross_rotor(n: u32) -> String {
    let (s1, s2) = stations(n);
    let l = 1.5 / n as f64;
    let (x1, x2) = (s1 as f64 * l, s2 as f64 * l);
    let nu = 2.11e11 / (2.0 * 8.12e10) - 1.0;
    format!(
        "material ross_steel {{ E: 2.11e11 Pa, nu: {nu}, rho: 7810 kg/m^3 }}
         rotor ross {{
             node a at 0 m
             node d1 at {x1} m
             node d2 at {x2} m
             node b at 1.5 m
             shaft a -> d1 {{ diameter: 50 mm, material: ross_steel, elements: {e1} }}
             shaft d1 -> d2 {{ diameter: 50 mm, material: ross_steel, elements: {e2} }}
             shaft d2 -> b {{ diameter: 50 mm, material: ross_steel, elements: {e3} }}
             disk one at d1 {{ inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: ross_steel }}
             disk two at d2 {{ inner_radius: 25 mm, outer_radius: 140 mm, thickness: 70 mm, material: ross_steel }}
             bearing l at a {{ k: 1e6 N/m, c: 2e3 N*s/m }}
             bearing r at b {{ k: 1e6 N/m, c: 2e3 N*s/m }}
         }}",
        e1 = s1,
        e2 = s2 - s1,
        e3 = n - s2,
    )
}

/// The disks' stations round(N/3), round(2N/3), counted from 0.
pub fn stations(n: u32) -> (u32, u32) {
    let third = |k: u32| (k as f64 * n as f64 / 3.0).round() as u32;
    (third(1), third(2))
}
