#pragma once
/// @file washout.hpp
/// Umbrella header: the whole public API of the quasi-optimum washout library.

#include "washout/classical.hpp"
#include "washout/frames.hpp"
#include "washout/heading.hpp"
#include "washout/hosts.hpp"
#include "washout/law_limits.hpp"
#include "washout/laws.hpp"
#include "washout/limiter.hpp"
#include "washout/linear.hpp"
#include "washout/machine.hpp"
#include "washout/parameters.hpp"
#include "washout/penalties.hpp"
#include "washout/pipeline.hpp"
#include "washout/playback.hpp"
#include "washout/presets.hpp"
#include "washout/referee.hpp"
#include "washout/sample.hpp"
#include "washout/sensed.hpp"
#include "washout/stepper.hpp"
#include "washout/version.hpp"
#include "washout/vestibular.hpp"
