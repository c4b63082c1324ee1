/* channels.c - the output-channel table and its lookups (see channels.h). */
#include "model/channels.h"
#include "base/base.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

static const hn_channel_info TABLE[HN_CH_COUNT] = {
#define HN_CHANNEL_ROW(id_, name_, unit_, shown_, label_, short_, axis_, score_, flags_, cfc_,     \
                       cfc_src_, conv_)                                                            \
    {HN_CH_##id_, name_,  unit_,  shown_, label_,   short_,                                        \
     axis_,       score_, flags_, cfc_,   cfc_src_, conv_},
    HN_CHANNELS(HN_CHANNEL_ROW)
#undef HN_CHANNEL_ROW
};

double hn_frame_s_from_m(hn_axis axis, double value)
{
    return axis == HN_AXIS_Z || axis == HN_AXIS_PITCH ? -value : value;
}

const char *hn_channel_filter_text(const hn_channel_info *c, char *out, size_t len)
{
    if (c && c->cfc != HN_CFC_NONE)
        snprintf(out, len, "CFC %d", c->cfc);
    else
        snprintf(out, len, "none");
    return out;
}

const hn_channel_info *hn_channel_get(hn_channel_id id)
{
    return (unsigned)id < HN_CH_COUNT ? &TABLE[id] : NULL;
}

const char *hn_channel_name(hn_channel_id id)
{
    const hn_channel_info *c = hn_channel_get(id);
    return c && !(c->flags & HN_CH_PER_JOINT) ? c->name : NULL;
}

/* Fill a "%s" pattern (at most one) with arg. */
static const char *fill(const char *pattern, const char *arg, char *out, size_t len)
{
    const char *s = strstr(pattern, "%s");
    if (!s)
        snprintf(out, len, "%s", pattern);
    else
        snprintf(out, len, "%.*s%s%s", (int)(s - pattern), pattern, arg ? arg : "", s + 2);
    return out;
}

const char *hn_channel_name_of(hn_channel_id id, const char *joint, char *out, size_t len)
{
    const hn_channel_info *c = hn_channel_get(id);
    return fill(c ? c->name : "", joint, out, len);
}

const hn_channel_info *hn_channel_of_score(int k)
{
    for (int i = 0; i < HN_CH_COUNT; i++)
        if (k >= 0 && TABLE[i].score_index == k)
            return &TABLE[i];
    return NULL;
}

/* "c<k>c<k+1>" or "c<k>t1" (geometry.c names the joints so). */
static int is_joint(const char *s, size_t n)
{
    if (n < 4 || s[0] != 'c' || !isdigit((unsigned char)s[1]))
        return 0;
    size_t i = 1;
    int a = 0;
    while (i < n && isdigit((unsigned char)s[i]))
        a = 10 * a + (s[i++] - '0');
    if (n - i == 2 && s[i] == 't' && s[i + 1] == '1')
        return 1;
    if (i >= n || s[i++] != 'c' || i >= n)
        return 0;
    int b = 0;
    for (; i < n; i++) {
        if (!isdigit((unsigned char)s[i]))
            return 0;
        b = 10 * b + (s[i] - '0');
    }
    return b == a + 1;
}

/* Does text match pattern, where "%s" stands for a joint name? */
static int matches(const char *pattern, const char *text, char *joint, size_t joint_len)
{
    const char *s = strstr(pattern, "%s");
    if (!s)
        return !strcmp(pattern, text);
    size_t pre = (size_t)(s - pattern), post = strlen(s + 2), n = strlen(text);
    if (n < pre + post || strncmp(text, pattern, pre) || strcmp(text + n - post, s + 2))
        return 0;
    size_t jn = n - pre - post;
    if (!is_joint(text + pre, jn))
        return 0;
    if (joint && joint_len)
        snprintf(joint, joint_len, "%.*s", (int)jn, text + pre);
    return 1;
}

const hn_channel_info *hn_channel_lookup(const char *name, char *joint, size_t joint_len)
{
    if (joint && joint_len)
        joint[0] = '\0';
    for (int i = 0; name && i < HN_CH_COUNT; i++)
        if (matches(TABLE[i].name, name, joint, joint_len))
            return &TABLE[i];
    return NULL;
}

int hn_joint_display_name(const char *joint, char *out, size_t len)
{
    size_t n = strlen(joint);
    if (!is_joint(joint, n))
        return 0;
    /* "c2c3" -> "C2–C3", "c7t1" -> "C7–T1" */
    const char *second = strpbrk(joint + 1, "ct");
    snprintf(out, len, "C%.*s–%c%s", (int)(second - joint - 1), joint + 1,
             toupper((unsigned char)second[0]), second + 1);
    return 1;
}

/* The stem pattern of a row: its name without "_<unit>" (unit "1": the name). */
static size_t stem_len(const hn_channel_info *c)
{
    size_t n = strlen(c->name), u = strlen(c->unit);
    if (n > u + 1 && c->name[n - u - 1] == '_' && !strcmp(c->name + n - u, c->unit))
        return n - u - 1;
    return n;
}

/* The right quantity in other units (a table channel's name but for its
 * last part): an error saying which units, else HN_OK. corridor_only: the
 * corridor channels only. */
static hn_status unit_mistake(const char *name, const char *what, int corridor_only)
{
    const char *us = strrchr(name, '_');
    for (int i = 0; us && i < HN_CH_COUNT; i++) {
        const hn_channel_info *r = &TABLE[i];
        /* expected: a table name (< HN_NAME_LEN) with a joint name (< HN_NAME_LEN)
         * in its "%s", which this buffer holds whole */
        char stem[HN_NAME_LEN], joint[HN_NAME_LEN], expected[2 * HN_NAME_LEN];
        size_t k = stem_len(r);
        if (k == strlen(r->name) || (corridor_only && !(r->flags & HN_CH_CORRIDOR)))
            continue;
        snprintf(stem, sizeof stem, "%.*s", (int)k, r->name);
        char have[HN_NAME_LEN];
        snprintf(have, sizeof have, "%.*s", (int)(us - name), name);
        if (matches(stem, have, joint, sizeof joint))
            return hn_error(HN_ERR_INVALID, "%s: channel '%s' has units '%s'; expected %s", what,
                            name, us + 1,
                            hn_channel_name_of(r->id, joint, expected, sizeof expected));
    }
    return HN_OK;
}

hn_status hn_channel_check_unit(const char *name, const char *what)
{
    if (hn_channel_lookup(name, NULL, 0))
        return HN_OK;
    return unit_mistake(name, what, 0);
}

hn_status hn_channel_check(const char *name, const char *what)
{
    char example[HN_NAME_LEN];
    const hn_channel_info *c = hn_channel_lookup(name, NULL, 0);
    if (c && (c->flags & HN_CH_CORRIDOR))
        return HN_OK;
    if (c) /* a known channel without corridors (nic_m2ps2): it read "unknown" */
        return hn_error(HN_ERR_INVALID,
                        "%s: channel '%s' takes no corridor (`headneck channels` marks with C "
                        "those that do, such as %s, %s, %s)",
                        what, name, TABLE[HN_CH_HEAD_X].name, TABLE[HN_CH_HEAD_REL_T1].name,
                        hn_channel_name_of(HN_CH_JOINT_ANGLE, "c2c3", example, sizeof example));
    HN_TRY(unit_mistake(name, what, 1));
    return hn_error(HN_ERR_INVALID,
                    "%s: unknown channel '%s' (expected a simulator output such as %s, %s, %s)",
                    what, name, TABLE[HN_CH_HEAD_X].name, TABLE[HN_CH_HEAD_REL_T1].name,
                    hn_channel_name_of(HN_CH_JOINT_ANGLE, "c2c3", example, sizeof example));
}

/* A channel's label or short label with its joint's display name filled in;
 * the name itself (returns 0) if it is not a channel. */
static int label_of(const char *name, int short_label, char *out, size_t len)
{
    char joint[HN_NAME_LEN], shown[HN_NAME_LEN];
    const hn_channel_info *c = hn_channel_lookup(name, joint, sizeof joint);
    if (!c) {
        snprintf(out, len, "%s", name);
        return 0;
    }
    hn_joint_display_name(joint, shown, sizeof shown);
    fill(short_label ? c->short_label : c->label, joint[0] ? shown : "", out, len);
    return 1;
}

int hn_channel_label(const char *name, char *out, size_t len)
{
    return label_of(name, 0, out, len);
}

int hn_channel_short_label(const char *name, char *out, size_t len)
{
    return label_of(name, 1, out, len);
}

const char *hn_channel_unit_label(const char *name)
{
    const hn_channel_info *c = hn_channel_lookup(name, NULL, 0);
    return c ? c->unit_label : "";
}

int hn_channel_stem(const char *name, char *out, size_t len)
{
    char joint[HN_NAME_LEN];
    const hn_channel_info *c = hn_channel_lookup(name, joint, sizeof joint);
    if (!c) {
        snprintf(out, len, "%s", name);
        return 0;
    }
    char stem[HN_NAME_LEN];
    snprintf(stem, sizeof stem, "%.*s", (int)stem_len(c), c->name);
    fill(stem, joint, out, len);
    return 1;
}
