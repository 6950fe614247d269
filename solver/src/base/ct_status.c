#include "ct/base/ct_status.h"

const char* ct_strerror(ct_status s) {
  switch (s) {
#define CT_STATUS_MSG_(id, msg) case id: return msg;
    CT_STATUS_LIST(CT_STATUS_MSG_)
#undef CT_STATUS_MSG_
    default: return "unknown status";
  }
}

const char* ct_status_name(ct_status s) {
  switch (s) {
#define CT_STATUS_NAME_(id, msg) case id: return #id;
    CT_STATUS_LIST(CT_STATUS_NAME_)
#undef CT_STATUS_NAME_
    default: return "CT_STATUS_UNKNOWN";
  }
}
