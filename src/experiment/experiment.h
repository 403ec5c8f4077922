#pragma once

// An experiment (SPEC 9): the spec and its map collections, the runner (local threads,
// shards) and the results on disk (runs.csv, summary.csv, shard manifests, merge).
#include "experiment/experiment_results.h"
#include "experiment/experiment_runner.h"
#include "experiment/experiment_spec.h"
#include "experiment/run_output.h"
