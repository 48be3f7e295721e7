include(SaboModule)
# What every module shares: the error type for bad user input (core/Error.hpp).
sabo_module(NAME core)
