//! Front-end benchmarks (run on demand: `cargo bench --bench check`): parse + resolve + check of
//! the shipped test rig, and of a generated rotor of 10,000 shaft segments (one element each, so
//! 10,001 named stations and 10,000 statements: the checker's worst case per element).
//! Targets (issue #2): the rig well under 1 ms, 10,000 elements under 100 ms.

use std::path::Path;

use rotor::resolve::MemoryLoader;

fn main() {
    divan::main();
}

fn memory(text: String) -> MemoryLoader {
    MemoryLoader::single("model.rotor", text)
}

/// A 1 m shaft in `n` segments of one element each, with a bearing every 1,000 stations.
fn generated(n: usize) -> String {
    let mut s = String::from("use std::materials::steel\nrotor long {\n");
    for i in 0..=n {
        s.push_str(&format!("    node s{i} at {} mm\n", i as f64 * 1000.0 / n as f64));
    }
    for i in 0..n {
        s.push_str(&format!(
            "    shaft s{i} -> s{} {{ diameter: 20 mm, material: steel }}\n",
            i + 1
        ));
    }
    for i in (0..=n).step_by(1000) {
        s.push_str(&format!("    bearing b{i} at s{i} {{ k: 1e7 N/m, c: 100 N*s/m }}\n"));
    }
    s.push_str("}\nstudy m: modes of long { count: 6 }\n");
    s
}

#[divan::bench]
fn test_rig(bencher: divan::Bencher) {
    let text = include_str!("../models/test_rig.rotor").to_string();
    let loader = memory(text);
    bencher.bench(|| {
        let c = rotor::compile(Path::new("model.rotor"), &loader);
        assert!(!c.has_errors());
        c
    });
}

#[divan::bench(sample_count = 20)]
fn generated_10000_elements(bencher: divan::Bencher) {
    let loader = memory(generated(10_000));
    bencher.bench(|| {
        let c = rotor::compile(Path::new("model.rotor"), &loader);
        assert!(!c.has_errors());
        assert_eq!(c.model.as_ref().map(|m| m.rotors[0].shaft.len()), Some(10_000));
        c
    });
}
