#pragma once
/// \file discrimination.hpp
/// The discrimination module in one include: inclusion models (19)-(21), the vehicle
/// model builder (18)-(21), interval bound tightening, the MILPs of Theorems 1 and 2 (SOS-1 or
/// big-M), the detection-time search, the domain transit time, and Algorithm 4 online.
#include "discrimination/bound_tightening.hpp"
#include "discrimination/detectability.hpp"
#include "discrimination/horizon_milp.hpp"
#include "discrimination/inclusion_model.hpp"
#include "discrimination/invalidation.hpp"
#include "discrimination/vehicle_model.hpp"
