/* Portable MPC core: the one translation unit that defines the generated design arrays. */
#define MPC_PARAMS_IMPLEMENTATION
#include "mpc_params.h"
