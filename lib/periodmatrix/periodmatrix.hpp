// periodmatrix: the one public header. #include <periodmatrix/periodmatrix.hpp>, then
// find_package(periodmatrix) and link periodmatrix::periodmatrix. README.md, "Use as a library".
#pragma once
#include "api/analysis.hpp"   // load_surfaces, parse_precision, AnalysisOptions, analyze, Analysis, topology
#include "json/json.hpp"      // to_json (the CLI's schema)
#include "study/precision_study.hpp"  // precision_study, study_verdict (periodmatrix study)
