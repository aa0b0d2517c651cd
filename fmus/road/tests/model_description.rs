//! The committed modelDescription/Road.xml is the one the variable table writes.

#[test]
fn committed_model_description_matches_the_table() {
    fmu_checks::check_committed::<road_fmu::RoadFmu>().unwrap();
}

#[test]
fn reference_interface_table_matches_the_table() {
    fmu_checks::check_reference::<road_fmu::RoadFmu>().unwrap();
}

#[test]
fn documentation_page_matches_the_table_and_the_reference() {
    fmu_checks::check_documentation::<road_fmu::RoadFmu>(&["Units and signs", "Road"]).unwrap();
}

#[test]
fn terminals_match_the_table() {
    fmu_checks::check_terminals::<road_fmu::RoadFmu>().unwrap();
}
