// The kernel's private parts the fuzz harness drives directly (checkpoint
// files, expressions), compiled into the regression test: libscincus exports
// only the SDK.
#include "../../kernel/src/checkpoint.cpp"
#include "../../kernel/src/expression.cpp"
