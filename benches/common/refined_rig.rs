//! The shipped test rig (models/test_rig.rotor) with its six shaft segments cut into a chosen
//! number of elements each, for the simulation's mesh-convergence tests and benches (one text,
//! shared by `#[path]`).

/// `rig` (the shipped file's text) with the shaft segments, in file order (free end → damper →
/// left bearing → sensor → disk → right bearing → coupling), cut into `mesh` elements each.
pub fn refined_rig_text(rig: &str, mesh: &[u32; 6]) -> String {
    let mut segment = 0;
    let lines: Vec<String> = rig
        .lines()
        .map(|line| {
            if !line.trim_start().starts_with("shaft ") {
                return line.to_string();
            }
            let elements = mesh[segment];
            segment += 1;
            let body = match line.find(", elements:") {
                Some(at) => line[..at].to_string() + " }",
                None => line[..line.rfind('}').expect("shaft line")].trim_end().to_string() + " }",
            };
            body.replacen(" }", &format!(", elements: {elements} }}"), 1)
        })
        .collect();
    assert_eq!(segment, 6, "the rig's six shaft segments");
    lines.join("\n")
}
