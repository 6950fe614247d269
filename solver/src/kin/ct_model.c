#include "ct/kin/ct_model.h"

#include <stdio.h>
#include <string.h>

mjModel* ct_model_from_string(const char* xml, char* err, int err_sz) {
  static const char* name = "inline_model.xml";
  mjVFS vfs;
  mjModel* m = NULL;
  char msg[1000] = "";
  int sz, idx;

  if (!xml) {
    snprintf(err, (size_t)err_sz, "no MJCF text given");
    return NULL;
  }
  // a virtual file holding the text, compiled as if it were on disk
  mj_defaultVFS(&vfs);
  sz = (int)strlen(xml);
  if (mj_makeEmptyFileVFS(&vfs, name, sz) != 0 || (idx = mj_findFileVFS(&vfs, name)) < 0) {
    snprintf(err, (size_t)err_sz, "cannot create a virtual file of %d bytes", sz);
    mj_deleteVFS(&vfs);
    return NULL;
  }
  memcpy(vfs.filedata[idx], xml, (size_t)sz);
  m = mj_loadXML(name, &vfs, msg, (int)sizeof(msg));
  mj_deleteVFS(&vfs);
  if (!m) snprintf(err, (size_t)err_sz, "MJCF text: %s", msg);
  return m;
}

mjModel* ct_model_from_file(const char* path, char* err, int err_sz) {
  char msg[1000] = "";
  mjModel* m;
  FILE* fp = fopen(path, "rb");
  if (!fp) {
    snprintf(err, (size_t)err_sz, "%s: cannot open the model file", path);
    return NULL;
  }
  fclose(fp);
  m = mj_loadXML(path, NULL, msg, (int)sizeof(msg));
  if (!m) snprintf(err, (size_t)err_sz, "%s: %s", path, msg);
  return m;
}
