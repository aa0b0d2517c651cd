//! The committed modelDescription/ProfileEstimator.xml is the one the variable table writes.

#[test]
fn committed_model_description_matches_the_table() {
    fmu_checks::check_committed::<estimator_fmu::EstimatorFmu>().unwrap();
}

#[test]
fn reference_interface_table_matches_the_table() {
    fmu_checks::check_reference::<estimator_fmu::EstimatorFmu>().unwrap();
}

#[test]
fn documentation_page_matches_the_table_and_the_reference() {
    fmu_checks::check_documentation::<estimator_fmu::EstimatorFmu>(&[
        "Units and signs",
        "Vehicle",
        "Inverse",
        "Newmark",
    ])
    .unwrap();
}

#[test]
fn terminals_match_the_table() {
    fmu_checks::check_terminals::<estimator_fmu::EstimatorFmu>().unwrap();
}
