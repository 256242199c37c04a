// tgrsim-eval: the evaluator's program (`tgrsim eval`); metrics and MOTChallenge files only.
#include "apps/command_main.h"
#include "apps/eval_command.h"

int main(int argc, char** argv) { return tgrsim::apps::RunCommandLine(argc, argv, tgrsim::apps::AddEvalCommand); }
