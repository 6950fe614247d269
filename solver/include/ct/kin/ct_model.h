// ct_model.h: loading MuJoCo models from a file or from an MJCF string (inline test models,
// generated walkers), with errors into a caller buffer.
#ifndef CT_MODEL_H
#define CT_MODEL_H

#include <mujoco/mujoco.h>

// Compile an MJCF document held in memory. Returns NULL and writes a message into err.
mjModel* ct_model_from_string(const char* xml, char* err, int err_sz);

// Compile an MJCF file. Returns NULL and writes a message naming the file into err.
mjModel* ct_model_from_file(const char* path, char* err, int err_sz);

#endif
