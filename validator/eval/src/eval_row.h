// Internal to eval: the row of a case before anything ran (its name, clip, kind, label and start).
#pragma once

#include "han/validator/eval.h"

namespace han::validator {

EvalRow row_of(const EvalCase& c);

}  // namespace han::validator
