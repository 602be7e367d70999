// periodmatrix CLI: `periodmatrix study` (apps/cmd_study.cpp).
#pragma once

namespace pm::cli {

/// study MESH [--precisions 24,53,64,113,256] [--levels K] --out DIR [--quiet] (argv after "study").
int cmd_study(int argc, char** argv);

}  // namespace pm::cli
