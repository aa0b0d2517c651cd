//! The committed modelDescription/HalfCar.xml is the one the variable table writes.

#[test]
fn committed_model_description_matches_the_table() {
    fmu_checks::check_committed::<halfcar_fmu::HalfCarFmu>().unwrap();
}

#[test]
fn reference_interface_table_matches_the_table() {
    fmu_checks::check_reference::<halfcar_fmu::HalfCarFmu>().unwrap();
}

#[test]
fn documentation_page_matches_the_table_and_the_reference() {
    fmu_checks::check_documentation::<halfcar_fmu::HalfCarFmu>(&[
        "Units and signs",
        "Vehicle",
        "Newmark",
    ])
    .unwrap();
}

#[test]
fn terminals_match_the_table() {
    fmu_checks::check_terminals::<halfcar_fmu::HalfCarFmu>().unwrap();
}
