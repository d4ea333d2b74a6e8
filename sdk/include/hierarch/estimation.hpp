#pragma once
// Umbrella header of the estimation layer (F/T sensors, contact wrenches, CoP).
#include "hierarch/estimation/center_of_pressure.hpp"
#include "hierarch/estimation/contact_wrench_estimator.hpp"
#include "hierarch/estimation/sensor_sub_trees.hpp"
