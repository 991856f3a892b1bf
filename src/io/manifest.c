/* Manifest pieces (src/io/manifest.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "capmob.h"
#include "io/alloc.h"
#include "io/manifest.h"
#include "io/output.h"
#include "text/text.h"

json_object *
io_manifest_libraries(void)
{
    json_object *o = json_object_new_object();
    char buf[256], *line, *save = NULL;
    snprintf(buf, sizeof(buf), "%s", capmob_library_versions());
    for (line = strtok_r(buf, "\n", &save); line != NULL; line = strtok_r(NULL, "\n", &save))
    {
        char *sp = strchr(line, ' ');
        if (sp == NULL)
            continue;
        *sp = '\0';
        json_object_object_add(o, line, json_object_new_string(sp + 1));
    }
    return o;
}

const char *
io_json_str(json_object *o, const char *key)
{
    json_object *v;
    return json_object_object_get_ex(o, key, &v) ? json_object_get_string(v) : "";
}

char *
io_json_text(json_object *o, size_t *len)
{
    const char *js = json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_NOSLASHESCAPE);
    size_t l = strlen(js);
    char *withnl = io_malloc(l + 2);
    memcpy(withnl, js, l);
    withnl[l] = '\n';
    withnl[l + 1] = '\0';
    *len = l + 1;
    return withnl;
}

int
io_json_write(const char *path, json_object *o, char *msg, size_t len)
{
    size_t l;
    char *t = io_json_text(o, &l);
    int r = out_write_atomic(path, t, l, msg, len);
    free(t);
    return r;
}

int
io_json_write_dir(out_dir_t *d, const char *name, json_object *o, char *msg, size_t len)
{
    size_t l;
    char *t = io_json_text(o, &l);
    int r = out_dir_write(d, name, t, l, msg, len);
    free(t);
    return r;
}

int
io_manifest_table_name_ok(const char *file, const char *quantity)
{
    char want[64];
    if (capmob_quantity_from_name(quantity) < 0)
        return 0;
    snprintf(want, sizeof(want), "%s.csv", quantity);
    return !strcmp(file, want);
}

json_object *
io_manifest_columns(const char *table)
{
    json_object *a = json_object_new_array();
    const char *p = table;
    while (*p != '\0' && *p != '\n')
    {
        size_t l = strcspn(p, ",\n");
        char name[64];
        const char *meaning = "", *unit = "", *type = "";
        json_object *c = json_object_new_object();
        snprintf(name, sizeof(name), "%.*s", (int) FLINT_MIN(l, sizeof(name) - 1), p);
        text_column_describe(&meaning, &unit, &type, name);
        json_object_object_add(c, "name", json_object_new_string(name));
        json_object_object_add(c, "meaning", json_object_new_string(meaning));
        json_object_object_add(c, "unit", json_object_new_string(unit));
        json_object_object_add(c, "type", json_object_new_string(type));
        json_object_array_add(a, c);
        p += l;
        if (*p == ',')
            p++;
    }
    return a;
}
