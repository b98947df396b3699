#pragma once
/// @file
/// The baseline trackers the VFO law is compared with, one law per header: RAMSETE, Kanayama et
/// al. 1990, the LTV unicycle LQR and dynamic feedback linearisation, all on the skid-corrected
/// reference of corrected_reference.hpp.

#include "vfo/control/corrected_reference.hpp"
#include "vfo/control/dfl_controller.hpp"
#include "vfo/control/kanayama_controller.hpp"
#include "vfo/control/ltv_unicycle_controller.hpp"
#include "vfo/control/ramsete_controller.hpp"
