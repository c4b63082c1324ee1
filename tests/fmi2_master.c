/* fmi2_master.c - see fmi2_master.h. */
#include "fmi2_master.h"

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- modelDescription.xml: just the attributes a master needs -------- */

/* The value of attribute attr in the element starting at tag (up to its
 * '>'), quoted with " or '. 0 if found. */
static int attribute(const char *tag, const char *attr, char *out, size_t len)
{
    const char *end = strchr(tag, '>');
    size_t alen = strlen(attr);
    for (const char *p = tag; p && (!end || p < end); p = strstr(p + 1, attr)) {
        if (p == tag || strncmp(p, attr, alen) != 0)
            continue;
        char before = p[-1];
        const char *q = p + alen;
        while (*q == ' ')
            q++;
        if ((before != ' ' && before != '\n' && before != '\t' && before != '\r') || *q != '=')
            continue;
        q++;
        while (*q == ' ')
            q++;
        char quote = *q;
        if (quote != '"' && quote != '\'')
            return -1;
        const char *close = strchr(q + 1, quote);
        if (!close || (size_t)(close - q - 1) >= len)
            return -1;
        memcpy(out, q + 1, (size_t)(close - q - 1));
        out[close - q - 1] = '\0';
        return 0;
    }
    return -1;
}

/* The first element <name ...> (name followed by a space or newline). */
static const char *element(const char *xml, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = strchr(xml, '<'); p; p = strchr(p + 1, '<'))
        if (strncmp(p + 1, name, n) == 0 && strchr(" \t\r\n/>", p[1 + n]))
            return p;
    return NULL;
}

static char *read_text(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0, got;
    char chunk[4096];
    while ((got = fread(chunk, 1, sizeof chunk, fp)) > 0) {
        if (n + got + 1 > cap) {
            cap = 2 * (n + got + 1);
            char *bigger = realloc(buf, cap);
            if (!bigger) {
                free(buf);
                fclose(fp);
                return NULL;
            }
            buf = bigger;
        }
        memcpy(buf + n, chunk, got);
        n += got;
    }
    fclose(fp);
    if (buf)
        buf[n] = '\0';
    return buf;
}

int hn_fmi2_load(hn_fmi2_fmu *fmu, const char *dir, char *err, size_t errlen)
{
    memset(fmu, 0, sizeof *fmu);
    snprintf(fmu->dir, sizeof fmu->dir, "%s", dir);
    char path[1400], version[32];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    if (!(fmu->model_description = read_text(path))) {
        snprintf(err, errlen, "cannot read %s", path);
        return -1;
    }
    const char *root = element(fmu->model_description, "fmiModelDescription");
    const char *cs = element(fmu->model_description, "CoSimulation");
    if (!root || attribute(root, "fmiVersion", version, sizeof version) != 0 ||
        strcmp(version, "2.0") != 0) {
        snprintf(err, errlen, "%s: not an FMI 2.0 model description", path);
        goto fail;
    }
    if (attribute(root, "guid", fmu->guid, sizeof fmu->guid) != 0) {
        snprintf(err, errlen, "%s: fmiModelDescription has no guid", path);
        goto fail;
    }
    if (!cs || attribute(cs, "modelIdentifier", fmu->model_identifier,
                         sizeof fmu->model_identifier) != 0) {
        snprintf(err, errlen, "%s: no CoSimulation element with a modelIdentifier", path);
        goto fail;
    }
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, fmu->model_identifier);
    if (!(fmu->library = dlopen(path, RTLD_NOW | RTLD_LOCAL))) {
        snprintf(err, errlen, "dlopen %s: %s", path, dlerror());
        goto fail;
    }
    /* dlsym's void * to a function pointer: copied, as POSIX allows */
#define HN_FMI2_RESOLVE(name)                                                                      \
    {                                                                                              \
        void *sym = dlsym(fmu->library, "fmi2" #name);                                             \
        if (!sym) {                                                                                \
            snprintf(err, errlen, "%s does not export fmi2" #name, path);                          \
            goto fail;                                                                             \
        }                                                                                          \
        memcpy(&fmu->name, &sym, sizeof sym);                                                      \
    }
    HN_FMI2_FUNCTIONS(HN_FMI2_RESOLVE)
#undef HN_FMI2_RESOLVE
    if (strcmp(fmu->GetVersion(), "2.0") != 0 ||
        strcmp(fmu->GetTypesPlatform(), fmi2TypesPlatform) != 0) {
        snprintf(err, errlen, "%s: version %s, types platform %s (want 2.0, %s)", path,
                 fmu->GetVersion(), fmu->GetTypesPlatform(), fmi2TypesPlatform);
        goto fail;
    }
    return 0;
fail:
    hn_fmi2_unload(fmu);
    return -1;
}

void hn_fmi2_unload(hn_fmi2_fmu *fmu)
{
    if (fmu->library)
        dlclose(fmu->library);
    free(fmu->model_description);
    memset(fmu, 0, sizeof *fmu);
}

long hn_fmi2_value_reference(const hn_fmi2_fmu *fmu, const char *name)
{
    char value[256];
    for (const char *p = element(fmu->model_description, "ScalarVariable"); p;
         p = element(p + 1, "ScalarVariable"))
        if (attribute(p, "name", value, sizeof value) == 0 && strcmp(value, name) == 0 &&
            attribute(p, "valueReference", value, sizeof value) == 0)
            return strtol(value, NULL, 10);
    return -1;
}

/* ---- instances ------------------------------------------------------- */

static void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    (void)instanceName;
    hn_fmi2_instance *in = env;
    hn_fmi2_message *m =
        &in->messages[in->n_messages < HN_FMI2_MAX_MESSAGES ? in->n_messages
                                                            : HN_FMI2_MAX_MESSAGES - 1];
    m->status = status;
    snprintf(m->category, sizeof m->category, "%s", category ? category : "");
    va_list ap;
    va_start(ap, message);
    vsnprintf(m->text, sizeof m->text, message, ap);
    va_end(ap);
    if (in->n_messages < HN_FMI2_MAX_MESSAGES)
        in->n_messages++;
    if (status == fmi2Error || status == fmi2Fatal)
        in->n_errors++;
}

/* file:// URI of an absolute path, with bytes outside the unreserved set
 * and '/' percent-encoded (RFC 3986). */
static void file_uri(const char *path, char *uri, size_t len)
{
    static const char hex[] = "0123456789ABCDEF";
    size_t j = (size_t)snprintf(uri, len, "file://");
    for (const unsigned char *p = (const unsigned char *)path; *p && j + 4 < len; p++) {
        if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
            strchr("-._~/", *p))
            uri[j++] = (char)*p;
        else {
            uri[j++] = '%';
            uri[j++] = hex[*p >> 4];
            uri[j++] = hex[*p & 15];
        }
    }
    uri[j] = '\0';
}

hn_fmi2_instance *hn_fmi2_instantiate(hn_fmi2_fmu *fmu, const char *name, int logging_on, char *err,
                                      size_t errlen)
{
    char resources[1200];
    snprintf(resources, sizeof resources, "%s/resources", fmu->dir);
    return hn_fmi2_instantiate_at(fmu, name, logging_on, resources, err, errlen);
}

hn_fmi2_instance *hn_fmi2_instantiate_at(hn_fmi2_fmu *fmu, const char *name, int logging_on,
                                         const char *resources, char *err, size_t errlen)
{
    char uri[4000];
    file_uri(resources, uri, sizeof uri);
    return hn_fmi2_instantiate_uri(fmu, name, logging_on, uri, err, errlen);
}

hn_fmi2_instance *hn_fmi2_instantiate_uri(hn_fmi2_fmu *fmu, const char *name, int logging_on,
                                          const char *uri, char *err, size_t errlen)
{
    hn_fmi2_instance *in = calloc(1, sizeof *in);
    if (!in) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    in->fmu = fmu;
    /* the callbacks' members are const: build them in place */
    const fmi2CallbackFunctions cb = {.logger = logger,
                                      .allocateMemory = calloc,
                                      .freeMemory = free,
                                      .stepFinished = NULL,
                                      .componentEnvironment = in};
    memcpy(&in->callbacks, &cb, sizeof cb);
    in->c = fmu->Instantiate(name, fmi2CoSimulation, fmu->guid, uri, &in->callbacks, fmi2False,
                             logging_on ? fmi2True : fmi2False);
    if (!in->c) {
        snprintf(err, errlen, "fmi2Instantiate failed: %s",
                 in->n_messages ? in->messages[in->n_messages - 1].text : "(no message)");
        free(in);
        return NULL;
    }
    return in;
}

void hn_fmi2_free_instance(hn_fmi2_instance *in)
{
    if (!in)
        return;
    if (in->c)
        in->fmu->FreeInstance(in->c);
    free(in);
}

fmi2Status hn_fmi2_initialize(hn_fmi2_instance *in, double t0, const fmi2ValueReference *vr,
                              const double *value, size_t n)
{
    const hn_fmi2_fmu *f = in->fmu;
    fmi2Status s = f->SetupExperiment(in->c, fmi2False, 0.0, t0, fmi2False, 0.0);
    if (s == fmi2OK && n)
        s = f->SetReal(in->c, vr, n, value);
    if (s == fmi2OK)
        s = f->EnterInitializationMode(in->c);
    if (s == fmi2OK)
        s = f->ExitInitializationMode(in->c);
    return s;
}

fmi2Status hn_fmi2_step_loop(hn_fmi2_instance *in, double t0, double h, int n,
                             fmi2ValueReference u_vr, hn_fmi2_input_fn u, void *user,
                             fmi2ValueReference y_vr, double *y, int *done)
{
    const hn_fmi2_fmu *f = in->fmu;
    fmi2Status s = fmi2OK;
    int k = 0;
    for (; k < n; k++) {
        double t = t0 + k * h, uk = u(t, user);
        if ((s = f->SetReal(in->c, &u_vr, 1, &uk)) != fmi2OK)
            break;
        if ((s = f->DoStep(in->c, t, h, fmi2True)) != fmi2OK)
            break;
        if ((s = f->GetReal(in->c, &y_vr, 1, &y[k])) != fmi2OK)
            break;
    }
    if (done)
        *done = k;
    return s;
}

int hn_fmi2_logged(const hn_fmi2_instance *in, const char *substring)
{
    for (int i = 0; i < in->n_messages; i++)
        if (strstr(in->messages[i].text, substring))
            return 1;
    return 0;
}
