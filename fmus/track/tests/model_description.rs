//! The committed modelDescription/Track.xml is the one the variable table writes.

#[test]
fn committed_model_description_matches_the_table() {
    fmu_checks::check_committed::<track_fmu::TrackFmu>().unwrap();
}

#[test]
fn reference_interface_table_matches_the_table() {
    fmu_checks::check_reference::<track_fmu::TrackFmu>().unwrap();
}

#[test]
fn documentation_page_matches_the_table_and_the_reference() {
    fmu_checks::check_documentation::<track_fmu::TrackFmu>(&[
        "Units and signs",
        "Track",
        "Window for long lines",
        "Newmark",
    ])
    .unwrap();
}

#[test]
fn terminals_match_the_table() {
    fmu_checks::check_terminals::<track_fmu::TrackFmu>().unwrap();
}
