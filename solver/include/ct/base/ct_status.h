// ct_status.h: status codes shared by every module of the Coach-Trainee library.
#ifndef CT_STATUS_H
#define CT_STATUS_H

// one X-macro list: the enum and the messages are generated from it
#define CT_STATUS_LIST(X)                                              \
  X(CT_OK,                "ok")                                        \
  X(CT_ERR_ARG,           "invalid argument")                          \
  X(CT_ERR_RANGE,         "value out of range")                        \
  X(CT_ERR_SIZE,          "dimension larger than the workspace")       \
  X(CT_ERR_LAPACK,        "LAPACK routine failed")                     \
  X(CT_ERR_NUMERIC,       "non-finite number")                         \
  X(CT_ERR_MODEL,         "model error")                               \
  X(CT_ERR_IO,            "input/output error")                        \
  X(CT_ERR_CONFIG,        "configuration error")                       \
  X(CT_ERR_NOMEM,         "out of memory")                             \
  X(CT_ERR_NOT_CONVERGED, "did not converge")

typedef enum ct_status_ {
#define CT_STATUS_ENUM_(id, msg) id,
  CT_STATUS_LIST(CT_STATUS_ENUM_)
#undef CT_STATUS_ENUM_
  CT_STATUS_COUNT
} ct_status;

// Bytes of an error message buffer that holds any message whole: a path of PATH_MAX (4096),
// a second one, and the reason. The commands' top-level buffers are this size, so that the
// reason at the end of a message about a long path is never cut.
#define CT_ERR_MSG_SZ 10240

// Human-readable message of a status code (never NULL).
const char* ct_strerror(ct_status s);

// Name of a status code, e.g. "CT_ERR_RANGE" (never NULL).
const char* ct_status_name(ct_status s);

#endif
