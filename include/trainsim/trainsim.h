/* trainsim.h - public entry point of the trainsim library.
 * Version, status codes and the caller-owned error buffer; includes every
 * other public header. */
#ifndef TRAINSIM_TRAINSIM_H
#define TRAINSIM_TRAINSIM_H

#include <stddef.h>

#define TS_VERSION "0.1.0"

#include "trainsim/status.h"
#include "trainsim/units.h"
#include "trainsim/stock.h"
#include "trainsim/route.h"
#include "trainsim/physics.h"
#include "trainsim/output.h"
#include "trainsim/sim.h"
#include "trainsim/advice.h"
#include "trainsim/opt.h"
#include "trainsim/timetable.h"
#include "trainsim/plot.h"
#include "trainsim/import.h"
#include "trainsim/ztrack.h"
#include "trainsim/dynamics.h"
#include "trainsim/pitch.h"
#include "trainsim/report.h"
#include "trainsim/blocking.h"

#endif
