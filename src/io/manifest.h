/* Manifests (JSON, json-c): the pieces that run, merge and check share. */
#ifndef CAPMOB_IO_MANIFEST_H
#define CAPMOB_IO_MANIFEST_H

#include <stddef.h>
#include <json-c/json.h>

/* the library versions (capmob_library_versions) as a JSON object */
json_object *io_manifest_libraries(void);
/* the column dictionary of a table (name, meaning, unit, type), from its
   header line (the text up to the first newline) */
json_object *io_manifest_columns(const char *table);
/* the string at key, or "" when it is missing */
const char *io_json_str(json_object *o, const char *key);
/* 1 when a manifest's table file is the plain name QUANTITY.csv of its
   (known) quantity: no directory part, no "..", so that a manifest cannot
   make merge or check read or write outside its directory */
int io_manifest_table_name_ok(const char *file, const char *quantity);
/* o as pretty JSON plus a newline (malloc'ed; *len its length) */
char *io_json_text(json_object *o, size_t *len);
/* o as pretty JSON plus a newline, written atomically; 0 or -1 with a message */
int io_json_write(const char *path, json_object *o, char *msg, size_t len);
/* the same into a staged output directory */
#include "io/output.h"
int io_json_write_dir(out_dir_t *d, const char *name, json_object *o, char *msg, size_t len);

#endif
