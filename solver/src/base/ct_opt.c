// ct_opt.c: option tables: defaults, reading, the range check, writing, the schema (ct_opt.h).
#include "ct/base/ct_opt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OPT_PI 3.14159265358979323846

static const char* const type_names[] = {"number", "integer", "bool", "string", "string",
                                         "custom", "number"};

static double* num_at(void* base, const ct_opt* o) { return (double*)((char*)base + o->offset); }
static int* int_at(void* base, const ct_opt* o) { return (int*)((char*)base + o->offset); }
static const double* cnum_at(const void* base, const ct_opt* o) {
  return (const double*)((const char*)base + o->offset);
}
static const int* cint_at(const void* base, const ct_opt* o) {
  return (const int*)((const char*)base + o->offset);
}

// the index of name among choices, or -1
static int choice_index(const char* const* choices, const char* name) {
  for (int i = 0; choices && choices[i]; i++)
    if (!strcmp(choices[i], name)) return i;
  return -1;
}

static int nchoices(const char* const* choices) {
  int n = 0;
  while (choices && choices[n]) n++;
  return n;
}

int ct_opt_defaults(const ct_opt* t, int n, void* base) {
  int ok = 0;
  for (int i = 0; i < n; i++) {
    const ct_opt* o = &t[i];
    char* end = NULL;
    double v;
    if (!o->def || o->type == CT_OPT_DOC) continue;
    switch (o->type) {
      case CT_OPT_NUM:
      case CT_OPT_DEG:
      case CT_OPT_INT:
        v = strtod(o->def, &end);
        if (!end || *end || end == o->def) ok = -1;
        if (o->type == CT_OPT_INT) *int_at(base, o) = (int)v;
        else *num_at(base, o) = o->type == CT_OPT_DEG ? v * OPT_PI / 180 : v;
        break;
      case CT_OPT_BOOL:
        if (strcmp(o->def, "true") && strcmp(o->def, "false")) ok = -1;
        *int_at(base, o) = !strcmp(o->def, "true");
        break;
      case CT_OPT_CHOICE:
        if (choice_index(o->choices, o->def) < 0) ok = -1;
        else *int_at(base, o) = choice_index(o->choices, o->def);
        break;
      case CT_OPT_STR:
        if (strlen(o->def) >= o->size) ok = -1;
        else snprintf((char*)base + o->offset, o->size, "%s", o->def);
        break;
      default:
        break;
    }
  }
  return ok;
}

int ct_opt_read(ct_cfg* c, ct_cfg_obj* obj, const ct_opt* t, int n, void* base) {
  for (int i = 0; i < n; i++) {
    const ct_opt* o = &t[i];
    double deg;
    switch (o->type) {
      case CT_OPT_NUM:
        ct_cfg_number(c, obj, o->key, num_at(base, o), o->lo, o->hi);
        break;
      case CT_OPT_DEG:
        // the round trip through degrees whether the key is given or not: the stored value is
        // the one the config's text gives
        deg = *num_at(base, o) * 180 / OPT_PI;
        ct_cfg_number(c, obj, o->key, &deg, o->lo, o->hi);
        *num_at(base, o) = deg * OPT_PI / 180;
        break;
      case CT_OPT_INT:
        ct_cfg_int(c, obj, o->key, int_at(base, o), (int)o->lo, (int)o->hi);
        break;
      case CT_OPT_BOOL:
        ct_cfg_bool(c, obj, o->key, int_at(base, o));
        break;
      case CT_OPT_CHOICE:
        ct_cfg_choice(c, obj, o->key, o->choices, int_at(base, o));
        break;
      case CT_OPT_STR:
        ct_cfg_string(c, obj, o->key, (char*)base + o->offset, (int)o->size);
        break;
      default:
        break;
    }
  }
  return !c->failed;
}

int ct_opt_check(const ct_opt* t, int n, const void* base, const char* prefix, char* err,
                 int err_sz) {
  for (int i = 0; i < n; i++) {
    const ct_opt* o = &t[i];
    double v;
    int bad = 0;
    switch (o->type) {
      case CT_OPT_NUM:
      case CT_OPT_DEG:
        v = *cnum_at(base, o) * (o->type == CT_OPT_DEG ? 180 / OPT_PI : 1);
        // a margin of one part in 1e12 for the round trip of degrees
        bad = !isfinite(v) || v < o->lo - 1e-12 * fabs(o->lo) || v > o->hi + 1e-12 * fabs(o->hi);
        break;
      case CT_OPT_INT:
        bad = *cint_at(base, o) < (int)o->lo || *cint_at(base, o) > (int)o->hi;
        break;
      case CT_OPT_BOOL:
        bad = *cint_at(base, o) != 0 && *cint_at(base, o) != 1;
        break;
      case CT_OPT_CHOICE:
        bad = *cint_at(base, o) < 0 || *cint_at(base, o) >= nchoices(o->choices);
        break;
      case CT_OPT_STR:
        bad = memchr((const char*)base + o->offset, 0, o->size) == NULL;
        break;
      default:
        break;
    }
    if (bad) {
      if (err && err_sz > 0) {
        if (o->type == CT_OPT_NUM || o->type == CT_OPT_DEG || o->type == CT_OPT_INT)
          snprintf(err, (size_t)err_sz, "%s%s%s: %g is out of range [%g, %g]", prefix ? prefix : "",
                   prefix ? "." : "", o->key,
                   o->type == CT_OPT_INT ? (double)*cint_at(base, o)
                                         : *cnum_at(base, o) * (o->type == CT_OPT_DEG ? 180 / OPT_PI : 1),
                   o->lo, o->hi);
        else
          snprintf(err, (size_t)err_sz, "%s%s%s: not a valid %s", prefix ? prefix : "",
                   prefix ? "." : "", o->key, type_names[o->type]);
      }
      return 0;
    }
  }
  return 1;
}

// the value of an option of base as JSON (NULL for a DOC row)
static cJSON* value_json(const ct_opt* o, const void* base) {
  int k;
  switch (o->type) {
    case CT_OPT_NUM:
      return cJSON_CreateNumber(*cnum_at(base, o));
    case CT_OPT_DEG:
      return cJSON_CreateNumber(*cnum_at(base, o) * 180 / OPT_PI);
    case CT_OPT_INT:
      return cJSON_CreateNumber(*cint_at(base, o));
    case CT_OPT_BOOL:
      return cJSON_CreateBool(*cint_at(base, o));
    case CT_OPT_CHOICE:
      k = *cint_at(base, o);
      return cJSON_CreateString(k >= 0 && k < nchoices(o->choices) ? o->choices[k] : "?");
    case CT_OPT_STR:
      return cJSON_CreateString((const char*)base + o->offset);
    default:
      return NULL;
  }
}

void ct_opt_write(cJSON* obj, const ct_opt* t, int n, const void* base) {
  for (int i = 0; i < n; i++) {
    cJSON* v = value_json(&t[i], base);
    if (v) cJSON_AddItemToObject(obj, t[i].key, v);
  }
}

cJSON* ct_opt_schema(const ct_opt* t, int n, const void* dflt) {
  cJSON* arr = cJSON_CreateArray();
  for (int i = 0; i < n; i++) {
    const ct_opt* o = &t[i];
    cJSON* e = cJSON_CreateObject();
    cJSON* v = dflt ? value_json(o, dflt) : NULL;
    cJSON_AddStringToObject(e, "key", o->key);
    cJSON_AddStringToObject(e, "type", o->type == CT_OPT_DOC ? "custom" : type_names[o->type]);
    if (v)
      cJSON_AddItemToObject(e, "default", v);
    else if (o->def)
      cJSON_AddStringToObject(e, "default", o->def);
    else
      cJSON_AddNullToObject(e, "default");
    if (o->type == CT_OPT_NUM || o->type == CT_OPT_DEG || o->type == CT_OPT_INT) {
      cJSON_AddNumberToObject(e, "min", o->lo);
      cJSON_AddNumberToObject(e, "max", o->hi);
    }
    if (o->type == CT_OPT_CHOICE) {
      cJSON* ch = cJSON_AddArrayToObject(e, "choices");
      for (int k = 0; o->choices && o->choices[k]; k++)
        cJSON_AddItemToArray(ch, cJSON_CreateString(o->choices[k]));
    }
    cJSON_AddStringToObject(e, "unit", o->unit ? o->unit : "");
    cJSON_AddStringToObject(e, "doc", o->doc ? o->doc : "");
    cJSON_AddItemToArray(arr, e);
  }
  return arr;
}
