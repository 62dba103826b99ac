//! Snapshots of the study tables `rotor run` prints for the shipped models (the numbers are
//! checked against closed forms and each other in analysis.rs and campbell.rs; these detect change).

use rotor::analysis::study::run;
use rotor::report::tables::table;

use crate::common::compile_repo;

#[test]
fn shipped_model_study_tables() {
    for path in ["models/test_rig.rotor", "models/damper_as_bearing.rotor"] {
        let model = compile_repo(path).model.expect("model");
        let mut text = String::new();
        for study in &model.studies {
            let title = format!("study {}: {} of {}", study.name, study.kind().keyword(), study.rotor);
            match run(&model, study) {
                Ok(result) => text.push_str(&table(&title, &result)),
                Err(e) => panic!("{title}: {e}"),
            }
            text.push('\n');
        }
        insta::assert_snapshot!(path.replace(['/', '.'], "_"), text);
    }
}
