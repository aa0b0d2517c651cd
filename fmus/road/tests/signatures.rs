//! Every export bound to the FMI 3 and FMI 2 typedefs of fmi-sys.

use road_fmu as fmu;

include!("../../signatures.rs");
