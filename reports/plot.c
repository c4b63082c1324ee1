/* plot.c - ticks, text, axes, series, legends and page furniture (plot.h). */
#include "plot.h"
#include "base/base.h"

#include <math.h>
#include <pango/pangocairo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- palette -------------------------------------------------------------- */
/* Opaque colours only: the corridor fill must read the same on every page
 * and pixel tests compare exact colours. */
const hn_rgb HN_COLOR_BACKGROUND = {1.0, 1.0, 1.0};
const hn_rgb HN_COLOR_TEXT = {0.10, 0.10, 0.10};
const hn_rgb HN_COLOR_GRID = {0.88, 0.88, 0.88};
const hn_rgb HN_COLOR_MODEL = {0.00, 0.27, 0.68};
const hn_rgb HN_COLOR_CORRIDOR_FILL = {0.80, 0.86, 0.80};
const hn_rgb HN_COLOR_CORRIDOR_EDGE = {0.45, 0.60, 0.45};
const hn_rgb HN_COLOR_MEAN = {0.30, 0.40, 0.30};
const hn_rgb HN_COLOR_ERROR = {0.80, 0.16, 0.10};
const hn_rgb HN_COLOR_SUPERIMPOSED = {0.60, 0.60, 0.60};
const hn_rgb HN_COLOR_THRESHOLD = {0.75, 0.10, 0.10};
const hn_rgb HN_COLOR_BEST = {0.90, 0.55, 0.00};
const hn_rgb HN_COLOR_SYNTHETIC = {0.85, 0.05, 0.05};
const hn_rgb HN_COLOR_SERIES[HN_SERIES_COLORS] = {
    {0.00, 0.27, 0.68}, {0.85, 0.45, 0.10}, {0.20, 0.60, 0.30},
    {0.55, 0.30, 0.65}, {0.60, 0.60, 0.60}, {0.10, 0.65, 0.75},
};

static void set_rgb(cairo_t *cr, hn_rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

/* Spacing, pt. */
#define GAP 3.0      /* between a label and what it labels */
#define TICK_LEN 3.0 /* outward tick marks */

/* ---- ticks ---------------------------------------------------------------- */
static double pow10i(int e) { return e >= 0 ? pow(10.0, e) : 1.0 / pow(10.0, -e); }

/* q rounded to an integer when within rounding noise of it. */
static double snap(double q)
{
    double r = round(q);
    return fabs(q - r) < 1e-9 * fmax(1.0, fabs(r)) ? r : q;
}

hn_status hn_ticks_nice(double min, double max, int max_count, hn_ticks *out)
{
    if (!isfinite(min) || !isfinite(max))
        return hn_error(HN_ERR_ARG, "ticks: range [%g, %g] is not finite", min, max);
    if (max_count < 3)
        return hn_error(HN_ERR_ARG, "ticks: max_count %d < 3", max_count);
    if (min > max) {
        double t = min;
        min = max;
        max = t;
    }
    double mag = fmax(fabs(min), fabs(max));
    if (mag > 1e300)
        return hn_error(HN_ERR_ARG, "ticks: range [%g, %g] too large", min, max);
    double half = max / 2 - min / 2;
    if (half <= 1e-12 * mag || half == 0.0) {
        /* A constant signal: pad by 10 % of its value (or 1 around zero). */
        double mid = min / 2 + max / 2;
        double pad = mag > 0 ? 0.1 * mag : 1.0;
        min = mid - pad;
        max = mid + pad;
        half = pad;
    }
    /* Try steps 1, 2, 5 x 10^e upward from a decade below the rough step and
     * keep the first (smallest) with at most max_count ticks. */
    int e = (int)floor(log10(2 * half / (max_count - 1))) - 1;
    static const int mult[3] = {1, 2, 5};
    for (;; e++) {
        for (int k = 0; k < 3; k++) {
            double step = e >= 0 ? mult[k] * pow10i(e) : mult[k] / pow10i(-e);
            double first = floor(snap(min / step));
            double last = ceil(snap(max / step));
            double count = last - first + 1;
            if (count > max_count)
                continue;
            out->step = step;
            out->first = first;
            out->count = (int)count;
            out->lo = first * step;
            out->hi = last * step;
            double tmag = fmax(fabs(out->lo), fabs(out->hi));
            out->exponent = 0;
            if (tmag >= 1e5 || (tmag > 0 && tmag < 1e-3))
                out->exponent = 3 * (int)floor(log10(tmag) / 3);
            out->decimals = out->exponent - e > 0 ? out->exponent - e : 0;
            return HN_OK;
        }
    }
}

double hn_ticks_value(const hn_ticks *t, int i) { return (t->first + i) * t->step; }

void hn_ticks_format(const hn_ticks *t, double value, char *buf, size_t len)
{
    double v = value / pow10i(t->exponent);
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%.*f", t->decimals, v);
    const char *digits = tmp;
    int negative = 0;
    if (tmp[0] == '-') {
        digits = tmp + 1;
        negative = strspn(digits, "0.") != strlen(digits); /* not "-0.00" */
    }
    snprintf(buf, len, "%s%s", negative ? "\xe2\x88\x92" : "", digits);
}

size_t hn_data_range(const double *v, size_t n, double *min, double *max)
{
    size_t seen = 0;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; v && i < n; i++) {
        if (!isfinite(v[i]))
            continue;
        lo = fmin(lo, v[i]);
        hi = fmax(hi, v[i]);
        seen++;
    }
    if (seen) {
        *min = lo;
        *max = hi;
    }
    return seen;
}

/* ---- text ----------------------------------------------------------------- */
/* <sub>…</sub> and <sup>…</sup> as explicit spans (70 % size, raised or
 * lowered by a fraction of the font size). Pango 1.50 draws its own
 * <sub>/<sup> (font_scale) at the wrong size under a scaled cairo matrix,
 * e.g. in the PNGs: a subscript came out larger than the text. Returns a
 * malloc'd string, or NULL if there is nothing to rewrite (or no memory). */
static char *rewrite_scripts(const char *markup, double size_pt)
{
    if (!strstr(markup, "<sub>") && !strstr(markup, "<sup>"))
        return NULL;
    char sub[80], sup[80];
    snprintf(sub, sizeof sub, "<span size=\"70%%\" rise=\"%ld\">", -lround(0.18 * size_pt * 1024));
    snprintf(sup, sizeof sup, "<span size=\"70%%\" rise=\"%ld\">", lround(0.38 * size_pt * 1024));
    size_t n = strlen(markup), cap = n * 8 + 1;
    char *out = malloc(cap), *o = out;
    if (!out)
        return NULL;
    for (const char *p = markup; *p;) {
        const char *rep = NULL;
        size_t skip = 0;
        if (!strncmp(p, "<sub>", 5))
            rep = sub, skip = 5;
        else if (!strncmp(p, "<sup>", 5))
            rep = sup, skip = 5;
        else if (!strncmp(p, "</sub>", 6) || !strncmp(p, "</sup>", 6))
            rep = "</span>", skip = 6;
        if (rep) {
            size_t k = strlen(rep);
            memcpy(o, rep, k);
            o += k;
            p += skip;
        } else {
            *o++ = *p++;
        }
    }
    *o = '\0';
    return out;
}

static PangoLayout *make_layout(cairo_t *cr, const char *markup, hn_font font)
{
    PangoLayout *layout = pango_cairo_create_layout(cr);
    /* Unhinted metrics, so that text measures the same on PDF and PNG. */
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    pango_cairo_context_set_font_options(pango_layout_get_context(layout), fo);
    cairo_font_options_destroy(fo);
    /* 72 dpi: a point is one user unit. (An absolute size would do for
     * plain text, but Pango scales <sub>/<sup> and size="smaller" from the
     * point size at the context's resolution, 96 dpi by default, which drew
     * subscripts a third larger than the text around them.) */
    pango_cairo_context_set_resolution(pango_layout_get_context(layout), 72.0);
    pango_layout_context_changed(layout);

    PangoFontDescription *fd = pango_font_description_from_string(HN_FONT_FAMILY);
    pango_font_description_set_size(fd, (int)lround(font.size * PANGO_SCALE));
    if (font.bold)
        pango_font_description_set_weight(fd, PANGO_WEIGHT_BOLD);
    pango_layout_set_font_description(layout, fd);
    pango_font_description_free(fd);

    if (!markup)
        markup = "";
    char *fixed = rewrite_scripts(markup, font.size);
    const char *mk = fixed ? fixed : markup;
    if (pango_parse_markup(mk, -1, 0, NULL, NULL, NULL, NULL))
        pango_layout_set_markup(layout, mk, -1);
    else
        pango_layout_set_text(layout, markup, -1);
    free(fixed);
    return layout;
}

static void layout_size(PangoLayout *layout, double *x, double *y, double *w, double *h)
{
    PangoRectangle logical;
    pango_layout_get_extents(layout, NULL, &logical);
    if (x)
        *x = (double)logical.x / PANGO_SCALE;
    if (y)
        *y = (double)logical.y / PANGO_SCALE;
    if (w)
        *w = (double)logical.width / PANGO_SCALE;
    if (h)
        *h = (double)logical.height / PANGO_SCALE;
}

void hn_text_size(cairo_t *cr, const char *markup, hn_font font, double *w, double *h)
{
    PangoLayout *layout = make_layout(cr, markup, font);
    layout_size(layout, NULL, NULL, w, h);
    g_object_unref(layout);
}

static void anchor_fraction(hn_anchor a, double *fx, double *fy)
{
    *fx = (a % 3) * 0.5;
    *fy = (a / 3) * 0.5;
}

static void show_layout(cairo_t *cr, PangoLayout *layout, hn_rgb color, double x, double y,
                        hn_anchor anchor, double angle_rad)
{
    double lx, ly, w, h, fx, fy;
    layout_size(layout, &lx, &ly, &w, &h);
    anchor_fraction(anchor, &fx, &fy);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    if (angle_rad != 0.0)
        cairo_rotate(cr, -angle_rad);
    cairo_move_to(cr, -lx - fx * w, -ly - fy * h);
    set_rgb(cr, color);
    pango_cairo_update_layout(cr, layout);
    pango_cairo_show_layout(cr, layout);
    cairo_restore(cr);
}

void hn_text_draw(cairo_t *cr, const char *markup, hn_font font, hn_rgb color, double x, double y,
                  hn_anchor anchor, double angle_rad)
{
    PangoLayout *layout = make_layout(cr, markup, font);
    show_layout(cr, layout, color, x, y, anchor, angle_rad);
    g_object_unref(layout);
}

double hn_text_block(cairo_t *cr, const char *markup, hn_font font, hn_rgb color, double x,
                     double y, double width)
{
    PangoLayout *layout = make_layout(cr, markup, font);
    pango_layout_set_width(layout, (int)(width * PANGO_SCALE));
    pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
    double h;
    layout_size(layout, NULL, NULL, NULL, &h);
    show_layout(cr, layout, color, x, y, HN_ANCHOR_TOP_LEFT, 0.0);
    g_object_unref(layout);
    return h;
}

static const hn_font FONT_PANEL_TITLE = {HN_FONT_LABEL + 1.0, 1};
static const hn_font FONT_LABEL = {HN_FONT_LABEL, 0};
static const hn_font FONT_TICK = {HN_FONT_TICK, 0};
static const hn_font FONT_LEGEND = {HN_FONT_LEGEND, 0};

/* ---- axes ----------------------------------------------------------------- */
void hn_axes_init(hn_axes *ax, double x, double y, double w, double h)
{
    memset(ax, 0, sizeof *ax);
    ax->box_x = x;
    ax->box_y = y;
    ax->box_w = w;
    ax->box_h = h;
    ax->y_margin = 0.03;
}

void hn_axes_set_labels(hn_axes *ax, const char *title, const char *x_label, const char *y_label)
{
    ax->title = title;
    ax->x_label = x_label;
    ax->y_label = y_label;
}

void hn_axes_fix_x(hn_axes *ax, double lo, double hi)
{
    ax->x_fixed = 1;
    ax->x_min = fmin(lo, hi);
    ax->x_max = fmax(lo, hi);
}

void hn_axes_fix_y(hn_axes *ax, double lo, double hi)
{
    ax->y_fixed = 1;
    ax->y_min = fmin(lo, hi);
    ax->y_max = fmax(lo, hi);
}

static void include(double *amin, double *amax, int *seen, const double *v, size_t n)
{
    double lo, hi;
    if (!hn_data_range(v, n, &lo, &hi))
        return;
    if (!*seen) {
        *amin = lo;
        *amax = hi;
    } else {
        *amin = fmin(*amin, lo);
        *amax = fmax(*amax, hi);
    }
    *seen = 1;
}

void hn_axes_include_y(hn_axes *ax, const double *v, size_t n)
{
    if (!ax->y_fixed)
        include(&ax->y_min, &ax->y_max, &ax->y_seen, v, n);
}

void hn_axes_set_categories(hn_axes *ax, const char *const *labels, int n)
{
    if (n > HN_AXES_MAX_CATEGORIES)
        n = HN_AXES_MAX_CATEGORIES;
    ax->ncat = n;
    for (int i = 0; i < n; i++)
        ax->cat_label[i] = labels ? labels[i] : NULL;
    hn_axes_fix_x(ax, 0, n);
}

/* Whether tick i of t lies within [lo, hi] (to rounding). */
static int tick_inside(const hn_ticks *t, int i, double lo, double hi)
{
    double v = hn_ticks_value(t, i), eps = 1e-9 * t->step;
    return v >= lo - eps && v <= hi + eps;
}

/* Ticks for one axis and the limits they imply. */
static hn_status axis_ticks(int fixed, int seen, double dmin, double dmax, double margin,
                            int max_count, hn_ticks *t, double *lo, double *hi)
{
    if (!fixed && !seen) {
        dmin = 0.0;
        dmax = 1.0;
    }
    if (!fixed && margin > 0) {
        double pad = margin * (dmax / 2 - dmin / 2) * 2;
        dmin -= pad;
        dmax += pad;
    }
    hn_status st = hn_ticks_nice(dmin, dmax, max_count, t);
    if (st)
        return st;
    if (fixed && dmax > dmin) {
        *lo = dmin;
        *hi = dmax;
    } else {
        *lo = fmin(t->lo, dmin);
        *hi = fmax(t->hi, dmax);
    }
    return HN_OK;
}

static void label_with_exponent(char *out, size_t len, const char *label, int exponent)
{
    if (exponent)
        snprintf(out, len, "%s  ×10<sup>%d</sup>", label ? label : "", exponent);
    else
        snprintf(out, len, "%s", label ? label : "");
}

/* Widest tick label of t within [lo, hi]. */
static double widest_label(cairo_t *cr, const hn_ticks *t, double lo, double hi)
{
    double wmax = 0.0;
    char buf[64];
    for (int i = 0; i < t->count; i++) {
        if (!tick_inside(t, i, lo, hi))
            continue;
        double w, h;
        hn_ticks_format(t, hn_ticks_value(t, i), buf, sizeof buf);
        hn_text_size(cr, buf, FONT_TICK, &w, &h);
        wmax = fmax(wmax, w);
    }
    return wmax;
}

static hn_status layout_pass(hn_axes *ax, cairo_t *cr, double tw, double th);

/* A category label wrapped to width (word boundaries), centred. */
static PangoLayout *category_layout(cairo_t *cr, const char *markup, double width)
{
    PangoLayout *layout = make_layout(cr, markup, FONT_TICK);
    pango_layout_set_width(layout, (int)(width * PANGO_SCALE));
    pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
    return layout;
}

hn_status hn_axes_layout(hn_axes *ax, cairo_t *cr)
{
    double tw, th; /* a tick label's height */
    hn_text_size(cr, "0", FONT_TICK, &tw, &th);
    ax->cat_label_h = th;
    ax->cat_wrap_w = 0.0;
    for (int pass = 0; pass < 2; pass++) {
        hn_status st = layout_pass(ax, cr, tw, th);
        if (st || ax->ncat <= 0 || pass == 1)
            return st;
        /* Categories: wrap each label to its slot; if one takes more than a
         * line, lay out again with the room it needs below the axis. */
        ax->cat_wrap_w = fmax(ax->pw / ax->ncat - 4.0, 10.0);
        double hmax = th;
        for (int i = 0; i < ax->ncat; i++) {
            if (!ax->cat_label[i])
                continue;
            PangoLayout *l = category_layout(cr, ax->cat_label[i], ax->cat_wrap_w);
            double h;
            layout_size(l, NULL, NULL, NULL, &h);
            g_object_unref(l);
            hmax = fmax(hmax, h);
        }
        if (hmax <= th + 0.5)
            return HN_OK;
        ax->cat_label_h = hmax;
    }
    return HN_OK;
}

static hn_status layout_pass(hn_axes *ax, cairo_t *cr, double tw, double th)
{
    double title_h = 0.0, xl_h = 0.0, yl_h = 0.0, w;
    if (ax->title && *ax->title) {
        hn_text_size(cr, ax->title, FONT_PANEL_TITLE, &w, &title_h);
        title_h += GAP;
    }

    /* Vertical budget first: it does not depend on the tick values. */
    double top = title_h + th / 2; /* room for the top tick label */
    label_with_exponent(ax->x_label_full, sizeof ax->x_label_full, ax->x_label, 0);
    if (ax->x_label_full[0])
        hn_text_size(cr, ax->x_label_full, FONT_LABEL, &w, &xl_h);
    double bottom =
        TICK_LEN + GAP + (ax->ncat > 0 ? ax->cat_label_h : th) + (xl_h > 0 ? GAP + xl_h : 0);
    ax->ph = ax->box_h - top - bottom;
    if (ax->ph < 3 * th)
        return hn_error(HN_ERR_ARG, "plot: panel '%s' is too small (%.0f pt high) for its labels",
                        ax->title ? ax->title : "", ax->box_h);
    ax->py = ax->box_y + top;

    /* y ticks: as many as fit at 2 label heights apart. */
    int ymax = (int)floor(ax->ph / (2.0 * th)) + 1;
    ymax = ymax > 8 ? 8 : ymax < 3 ? 3 : ymax;
    hn_status st = axis_ticks(ax->y_fixed, ax->y_seen, ax->y_min, ax->y_max, ax->y_margin, ymax,
                              &ax->yt, &ax->y_lo, &ax->y_hi);
    if (st)
        return st;
    label_with_exponent(ax->y_label_full, sizeof ax->y_label_full, ax->y_label, ax->yt.exponent);
    if (ax->y_label_full[0])
        hn_text_size(cr, ax->y_label_full, FONT_LABEL, &w, &yl_h); /* drawn rotated */
    double ytw = widest_label(cr, &ax->yt, ax->y_lo, ax->y_hi);
    double left = (yl_h > 0 ? yl_h + GAP : 0) + ytw + GAP + TICK_LEN;

    /* x ticks: thin until the widest label plus a gap fits between ticks. */
    double right = 0.0;
    if (ax->ncat > 0) {
        ax->x_lo = 0;
        ax->x_hi = ax->ncat;
        memset(&ax->xt, 0, sizeof ax->xt);
        right = GAP;
        ax->pw = ax->box_w - left - right;
    } else {
        for (int xmax = 9; xmax >= 3; xmax--) {
            st = axis_ticks(ax->x_fixed, ax->x_seen, ax->x_min, ax->x_max, ax->x_margin, xmax,
                            &ax->xt, &ax->x_lo, &ax->x_hi);
            if (st)
                return st;
            double xtw = widest_label(cr, &ax->xt, ax->x_lo, ax->x_hi);
            right = xtw / 2 + GAP;
            ax->pw = ax->box_w - left - right;
            double spacing = ax->pw * ax->xt.step / (ax->x_hi - ax->x_lo);
            if (xtw + 2 * tw <= spacing)
                break;
        }
        label_with_exponent(ax->x_label_full, sizeof ax->x_label_full, ax->x_label,
                            ax->xt.exponent);
    }
    if (ax->pw < 3 * th)
        return hn_error(HN_ERR_ARG, "plot: panel '%s' is too narrow (%.0f pt) for its labels",
                        ax->title ? ax->title : "", ax->box_w);
    ax->px = ax->box_x + left;
    if (!(ax->y_hi > ax->y_lo) || !(ax->x_hi > ax->x_lo))
        return hn_error(HN_ERR_ARG, "plot: empty axis range");
    ax->laid_out = 1;
    return HN_OK;
}

void hn_axes_to_device(const hn_axes *ax, double x, double y, double *dx, double *dy)
{
    *dx = ax->px + (x - ax->x_lo) / (ax->x_hi - ax->x_lo) * ax->pw;
    *dy = ax->py + (ax->y_hi - y) / (ax->y_hi - ax->y_lo) * ax->ph;
}

void hn_axes_draw_frame(const hn_axes *ax, cairo_t *cr)
{
    char buf[64];
    cairo_save(cr);
    cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
    set_rgb(cr, HN_COLOR_BACKGROUND);
    cairo_fill(cr);

    /* grid */
    cairo_set_line_width(cr, 0.5);
    set_rgb(cr, HN_COLOR_GRID);
    double dx, dy;
    for (int i = 0; i < ax->yt.count; i++) {
        if (!tick_inside(&ax->yt, i, ax->y_lo, ax->y_hi))
            continue;
        hn_axes_to_device(ax, ax->x_lo, hn_ticks_value(&ax->yt, i), &dx, &dy);
        cairo_move_to(cr, ax->px, dy);
        cairo_line_to(cr, ax->px + ax->pw, dy);
    }
    for (int i = 0; ax->ncat == 0 && i < ax->xt.count; i++) {
        if (!tick_inside(&ax->xt, i, ax->x_lo, ax->x_hi))
            continue;
        hn_axes_to_device(ax, hn_ticks_value(&ax->xt, i), ax->y_lo, &dx, &dy);
        cairo_move_to(cr, dx, ax->py);
        cairo_line_to(cr, dx, ax->py + ax->ph);
    }
    cairo_stroke(cr);

    /* frame and ticks */
    set_rgb(cr, HN_COLOR_TEXT);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 0.6);
    double bottom = ax->py + ax->ph;
    for (int i = 0; i < ax->yt.count; i++) {
        if (!tick_inside(&ax->yt, i, ax->y_lo, ax->y_hi))
            continue;
        double v = hn_ticks_value(&ax->yt, i);
        hn_axes_to_device(ax, ax->x_lo, v, &dx, &dy);
        cairo_move_to(cr, ax->px, dy);
        cairo_line_to(cr, ax->px - TICK_LEN, dy);
        cairo_stroke(cr);
        hn_ticks_format(&ax->yt, v, buf, sizeof buf);
        hn_text_draw(cr, buf, FONT_TICK, HN_COLOR_TEXT, ax->px - TICK_LEN - GAP, dy,
                     HN_ANCHOR_RIGHT, 0.0);
    }
    double xt_h = 0.0, w;
    hn_text_size(cr, "0", FONT_TICK, &w, &xt_h);
    if (ax->ncat > 0) {
        double cw = ax->cat_wrap_w > 0 ? ax->cat_wrap_w : ax->pw / ax->ncat - 4.0;
        for (int i = 0; i < ax->ncat; i++) {
            hn_axes_to_device(ax, i + 0.5, ax->y_lo, &dx, &dy);
            if (!ax->cat_label[i])
                continue;
            PangoLayout *l = category_layout(cr, ax->cat_label[i], cw);
            show_layout(cr, l, HN_COLOR_TEXT, dx, bottom + TICK_LEN + GAP, HN_ANCHOR_TOP, 0.0);
            g_object_unref(l);
        }
        xt_h = ax->cat_label_h;
    } else {
        for (int i = 0; i < ax->xt.count; i++) {
            if (!tick_inside(&ax->xt, i, ax->x_lo, ax->x_hi))
                continue;
            double v = hn_ticks_value(&ax->xt, i);
            hn_axes_to_device(ax, v, ax->y_lo, &dx, &dy);
            cairo_move_to(cr, dx, bottom);
            cairo_line_to(cr, dx, bottom + TICK_LEN);
            cairo_stroke(cr);
            hn_ticks_format(&ax->xt, v, buf, sizeof buf);
            hn_text_draw(cr, buf, FONT_TICK, HN_COLOR_TEXT, dx, bottom + TICK_LEN + GAP,
                         HN_ANCHOR_TOP, 0.0);
        }
    }

    /* axis labels and title, at the edges of the panel's box */
    if (ax->x_label_full[0])
        hn_text_draw(cr, ax->x_label_full, FONT_LABEL, HN_COLOR_TEXT, ax->px + ax->pw / 2,
                     bottom + TICK_LEN + GAP + xt_h + GAP, HN_ANCHOR_TOP, 0.0);
    if (ax->y_label_full[0])
        hn_text_draw(cr, ax->y_label_full, FONT_LABEL, HN_COLOR_TEXT, ax->box_x,
                     ax->py + ax->ph / 2, HN_ANCHOR_TOP, HN_PI / 2);
    if (ax->title && *ax->title)
        hn_text_draw(cr, ax->title, FONT_PANEL_TITLE, HN_COLOR_TEXT, ax->px + ax->pw / 2, ax->box_y,
                     HN_ANCHOR_TOP, 0.0);
    cairo_restore(cr);
}

/* ---- series --------------------------------------------------------------- */
static void clip_to_plot(const hn_axes *ax, cairo_t *cr)
{
    cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
    cairo_clip(cr);
}

static void apply_style(cairo_t *cr, const hn_line_style *s)
{
    set_rgb(cr, s->color);
    cairo_set_line_width(cr, s->width > 0 ? s->width : 1.0);
    cairo_set_dash(cr, s->dash, s->dash ? s->ndash : 0, 0.0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void hn_axes_line(const hn_axes *ax, cairo_t *cr, const double *x, const double *y, size_t n,
                  const hn_line_style *style)
{
    cairo_save(cr);
    clip_to_plot(ax, cr);
    apply_style(cr, style);
    int pen_down = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) {
            pen_down = 0;
            continue;
        }
        double dx, dy;
        hn_axes_to_device(ax, x[i], y[i], &dx, &dy);
        if (pen_down)
            cairo_line_to(cr, dx, dy);
        else
            cairo_move_to(cr, dx, dy);
        pen_down = 1;
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

void hn_axes_band(const hn_axes *ax, cairo_t *cr, const double *x, const double *lo,
                  const double *hi, size_t n, hn_rgb fill)
{
    cairo_save(cr);
    clip_to_plot(ax, cr);
    set_rgb(cr, fill);
    size_t i = 0;
    while (i < n) {
        /* one run of points where x, lo and hi are all finite */
        while (i < n && !(isfinite(x[i]) && isfinite(lo[i]) && isfinite(hi[i])))
            i++;
        size_t start = i;
        while (i < n && isfinite(x[i]) && isfinite(lo[i]) && isfinite(hi[i]))
            i++;
        if (i - start < 2)
            continue;
        double dx, dy;
        for (size_t k = start; k < i; k++) {
            hn_axes_to_device(ax, x[k], lo[k], &dx, &dy);
            if (k == start)
                cairo_move_to(cr, dx, dy);
            else
                cairo_line_to(cr, dx, dy);
        }
        for (size_t k = i; k-- > start;) {
            hn_axes_to_device(ax, x[k], hi[k], &dx, &dy);
            cairo_line_to(cr, dx, dy);
        }
        cairo_close_path(cr);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

void hn_axes_hline(const hn_axes *ax, cairo_t *cr, double y, const hn_line_style *style,
                   const char *label)
{
    if (!isfinite(y) || y < ax->y_lo || y > ax->y_hi)
        return;
    double dx, dy;
    hn_axes_to_device(ax, ax->x_lo, y, &dx, &dy);
    cairo_save(cr);
    clip_to_plot(ax, cr);
    apply_style(cr, style);
    cairo_move_to(cr, ax->px, dy);
    cairo_line_to(cr, ax->px + ax->pw, dy);
    cairo_stroke(cr);
    if (label && *label) {
        double w, h;
        hn_text_size(cr, label, FONT_LEGEND, &w, &h);
        /* above the line, or below it when it runs along the top */
        int below = dy - ax->py < h + 2 * style->width;
        hn_text_draw(cr, label, FONT_LEGEND, style->color, ax->px + ax->pw - GAP,
                     below ? dy + style->width + 1 : dy - style->width - 1,
                     below ? HN_ANCHOR_TOP_RIGHT : HN_ANCHOR_BOTTOM_RIGHT, 0.0);
    }
    cairo_restore(cr);
}

void hn_axes_bars(const hn_axes *ax, cairo_t *cr, const hn_bars *b)
{
    if (b->ngroups <= 0 || b->nseries <= 0)
        return;
    const double fill_fraction = 0.75; /* of each category's width */
    double bar_w = fill_fraction / b->nseries;
    double base = fmin(fmax(0.0, ax->y_lo), ax->y_hi);
    double dx0, dy0, dx1, dy1;
    cairo_save(cr);
    clip_to_plot(ax, cr);
    for (int g = 0; g < b->ngroups; g++) {
        for (int s = 0; s < b->nseries; s++) {
            double v = b->value[g * b->nseries + s];
            if (!isfinite(v))
                continue;
            double x0 = g + 0.5 - fill_fraction / 2 + s * bar_w;
            hn_axes_to_device(ax, x0, base, &dx0, &dy0);
            hn_axes_to_device(ax, x0 + bar_w, v, &dx1, &dy1);
            cairo_rectangle(cr, dx0, fmin(dy0, dy1), dx1 - dx0, fabs(dy1 - dy0));
            set_rgb(cr, b->color ? b->color[s] : HN_COLOR_SERIES[s % HN_SERIES_COLORS]);
            cairo_fill_preserve(cr);
            set_rgb(cr, HN_COLOR_TEXT);
            cairo_set_line_width(cr, 0.4);
            cairo_stroke(cr);
        }
    }
    cairo_restore(cr);
    if (b->best_group < 0 || b->best_group >= b->ngroups)
        return;
    /* A triangle and "best" above the tallest bar of the best group. */
    double top = base;
    for (int s = 0; s < b->nseries; s++) {
        double v = b->value[b->best_group * b->nseries + s];
        if (isfinite(v))
            top = fmax(top, v);
    }
    hn_axes_to_device(ax, b->best_group + 0.5, fmin(top, ax->y_hi), &dx0, &dy0);
    const hn_font f = {HN_FONT_LEGEND, 1};
    double w, h, tri = 5.0;
    hn_text_size(cr, "best", f, &w, &h);
    double tip = dy0 - 2.0;
    if (tip - tri - h < ax->py) /* no room above: draw inside the bar */
        tip = ax->py + tri + h + 1.0;
    cairo_save(cr);
    set_rgb(cr, HN_COLOR_BEST);
    cairo_move_to(cr, dx0, tip);
    cairo_line_to(cr, dx0 - tri * 0.7, tip - tri);
    cairo_line_to(cr, dx0 + tri * 0.7, tip - tri);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_restore(cr);
    hn_text_draw(cr, "best", f, HN_COLOR_BEST, dx0, tip - tri, HN_ANCHOR_BOTTOM, 0.0);
}

/* ---- legend --------------------------------------------------------------- */
#define LEGEND_PAD 4.0
#define LEGEND_SAMPLE 18.0
#define LEGEND_MARGIN 5.0

void hn_legend_size(cairo_t *cr, const hn_legend_entry *e, int n, double *w, double *h)
{
    double wmax = 0.0, hsum = 0.0;
    for (int i = 0; i < n; i++) {
        double tw, th;
        hn_text_size(cr, e[i].label, FONT_LEGEND, &tw, &th);
        wmax = fmax(wmax, tw);
        hsum += th;
    }
    *w = 2 * LEGEND_PAD + LEGEND_SAMPLE + GAP + wmax;
    *h = 2 * LEGEND_PAD + hsum;
}

static void legend_origin(const hn_axes *ax, hn_corner c, double w, double h, double *x, double *y)
{
    int right = c == HN_CORNER_TOP_RIGHT || c == HN_CORNER_BOTTOM_RIGHT;
    int bottom = c == HN_CORNER_BOTTOM_RIGHT || c == HN_CORNER_BOTTOM_LEFT;
    *x = right ? ax->px + ax->pw - LEGEND_MARGIN - w : ax->px + LEGEND_MARGIN;
    *y = bottom ? ax->py + ax->ph - LEGEND_MARGIN - h : ax->py + LEGEND_MARGIN;
}

void hn_legend_draw(const hn_axes *ax, cairo_t *cr, const hn_legend_entry *e, int n,
                    hn_corner corner)
{
    if (n <= 0)
        return;
    double w, h, x, y;
    hn_legend_size(cr, e, n, &w, &h);
    legend_origin(ax, corner, w, h, &x, &y);
    cairo_save(cr);
    cairo_rectangle(cr, x, y, w, h);
    set_rgb(cr, HN_COLOR_BACKGROUND);
    cairo_fill_preserve(cr);
    set_rgb(cr, HN_COLOR_GRID);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    double row_y = y + LEGEND_PAD;
    for (int i = 0; i < n; i++) {
        double tw, th;
        hn_text_size(cr, e[i].label, FONT_LEGEND, &tw, &th);
        double mid = row_y + th / 2, sx = x + LEGEND_PAD;
        if (e[i].kind == HN_LEGEND_LINE) {
            apply_style(cr, &e[i].style);
            cairo_move_to(cr, sx, mid);
            cairo_line_to(cr, sx + LEGEND_SAMPLE, mid);
            cairo_stroke(cr);
        } else {
            double bh = fmin(th * 0.7, 8.0);
            cairo_rectangle(cr, sx, mid - bh / 2, LEGEND_SAMPLE, bh);
            set_rgb(cr, e[i].style.color);
            cairo_fill(cr);
        }
        hn_text_draw(cr, e[i].label, FONT_LEGEND, HN_COLOR_TEXT, sx + LEGEND_SAMPLE + GAP, mid,
                     HN_ANCHOR_LEFT, 0.0);
        row_y += th;
    }
    cairo_restore(cr);
}

hn_corner hn_legend_best_corner(const hn_axes *ax, cairo_t *cr, const hn_legend_entry *e, int n,
                                const double *const *x, const double *const *y, const size_t *len,
                                int nseries)
{
    static const hn_corner order[4] = {HN_CORNER_TOP_RIGHT, HN_CORNER_TOP_LEFT,
                                       HN_CORNER_BOTTOM_RIGHT, HN_CORNER_BOTTOM_LEFT};
    double w, h;
    hn_legend_size(cr, e, n, &w, &h);
    hn_corner best = order[0];
    size_t best_count = (size_t)-1;
    for (int c = 0; c < 4; c++) {
        double bx, by;
        legend_origin(ax, order[c], w, h, &bx, &by);
        size_t count = 0;
        for (int k = 0; k < nseries; k++) {
            for (size_t i = 0; x[k] && y[k] && i < len[k]; i++) {
                if (!isfinite(x[k][i]) || !isfinite(y[k][i]))
                    continue;
                double dx, dy;
                hn_axes_to_device(ax, x[k][i], y[k][i], &dx, &dy);
                if (dx >= bx - 2 && dx <= bx + w + 2 && dy >= by - 2 && dy <= by + h + 2)
                    count++;
            }
        }
        if (count < best_count) {
            best_count = count;
            best = order[c];
        }
    }
    return best;
}

/* ---- page furniture ------------------------------------------------------- */
double hn_title_draw(cairo_t *cr, const char *markup, double w)
{
    const hn_font f = {HN_FONT_TITLE, 1};
    double tw, th;
    hn_text_size(cr, markup, f, &tw, &th);
    hn_text_draw(cr, markup, f, HN_COLOR_TEXT, w / 2, GAP, HN_ANCHOR_TOP, 0.0);
    return GAP + th + GAP;
}

#define FOOTER_MARGIN 8.0

double hn_footer_height(cairo_t *cr)
{
    const hn_font f = {HN_FONT_FOOTER, 0};
    double w, h;
    hn_text_size(cr, "Ag", f, &w, &h);
    return h + 2 * GAP;
}

double hn_footer_draw(cairo_t *cr, const char *markup, double w, double h)
{
    const hn_font f = {HN_FONT_FOOTER, 0};
    const hn_rgb grey = {0.35, 0.35, 0.35};
    PangoLayout *layout = make_layout(cr, markup, f);
    /* Word-wrapped to at most two lines (the provenance must not be cut off
     * on a page that names model, case, input and corridors); a third line's
     * worth is ellipsized. */
    pango_layout_set_width(layout, (int)((w - 2 * FOOTER_MARGIN) * PANGO_SCALE));
    pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
    pango_layout_set_height(layout, -2);
    pango_layout_set_ellipsize(layout, PANGO_ELLIPSIZE_END);
    double lx, ly, lw, lh;
    layout_size(layout, &lx, &ly, &lw, &lh);
    double fh = fmax(hn_footer_height(cr), lh + 2 * GAP);
    show_layout(cr, layout, grey, FOOTER_MARGIN, h - GAP, HN_ANCHOR_BOTTOM_LEFT, 0.0);
    g_object_unref(layout);
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(cr, 0.4);
    cairo_move_to(cr, FOOTER_MARGIN, h - fh);
    cairo_line_to(cr, w - FOOTER_MARGIN, h - fh);
    cairo_stroke(cr);
    cairo_restore(cr);
    return fh;
}

double hn_synthetic_mark(cairo_t *cr, double x, double y)
{
    const hn_font f = {HN_FONT_LABEL, 1};
    const char *text = "SYNTHETIC DATA";
    double w, h, pad = 3.0;
    hn_text_size(cr, text, f, &w, &h);
    cairo_save(cr);
    cairo_rectangle(cr, x - w - 2 * pad, y, w + 2 * pad, h + 2 * pad);
    set_rgb(cr, HN_COLOR_BACKGROUND);
    cairo_fill_preserve(cr);
    set_rgb(cr, HN_COLOR_SYNTHETIC);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    cairo_restore(cr);
    hn_text_draw(cr, text, f, HN_COLOR_SYNTHETIC, x - pad, y + pad, HN_ANCHOR_TOP_RIGHT, 0.0);
    return h + 2 * pad;
}

#define FIGURE_MARGIN 8.0

void hn_figure_frame(cairo_t *cr, double w, double h, const char *title, const char *footer,
                     int synthetic, double *y0, double *y1)
{
    double top = FIGURE_MARGIN, right = w;
    if (synthetic) {
        const hn_font f = {HN_FONT_LABEL, 1};
        double mw, mh;
        hn_text_size(cr, "SYNTHETIC DATA", f, &mw, &mh);
        double mark_h = hn_synthetic_mark(cr, w - FIGURE_MARGIN, FIGURE_MARGIN / 2);
        right = w - FIGURE_MARGIN - mw - 6.0 - 4 * GAP; /* marker + clear space */
        top = fmax(top, FIGURE_MARGIN / 2 + mark_h + GAP);
    }
    if (title && *title) {
        const hn_font f = {HN_FONT_TITLE, 1};
        double tw, th;
        hn_text_size(cr, title, f, &tw, &th);
        /* centred on the page if it clears the marker, else in what is left;
         * a title wider than that wraps there (it ran off the page, or
         * over the SYNTHETIC marker) */
        double cx = w / 2, room = right - FIGURE_MARGIN;
        if (tw > room) {
            th = hn_text_block(cr, title, f, HN_COLOR_TEXT, FIGURE_MARGIN, FIGURE_MARGIN / 2, room);
        } else {
            if (cx + tw / 2 > right)
                cx = fmax(FIGURE_MARGIN + tw / 2, right - tw / 2);
            hn_text_draw(cr, title, f, HN_COLOR_TEXT, cx, FIGURE_MARGIN / 2, HN_ANCHOR_TOP, 0.0);
        }
        top = fmax(top, FIGURE_MARGIN / 2 + th + 2 * GAP);
    }
    double bottom = footer && *footer ? hn_footer_draw(cr, footer, w, h) : 0.0;
    *y0 = top;
    *y1 = h - bottom - GAP;
}

/* ---- tables --------------------------------------------------------------- */
static int is_number(const char *s)
{
    if (!s || !*s)
        return 0;
    if (!strncmp(s, "\xe2\x88\x92", 3)) /* typographic minus */
        s += 3;
    char *end;
    strtod(s, &end);
    while (*end == ' ')
        end++;
    return end != s && *end == '\0';
}

double hn_table_draw(cairo_t *cr, double x, double y, double max_w, const char *const *cell,
                     int nrow, int ncol, double font_size)
{
    if (nrow <= 0 || ncol <= 0)
        return 0.0;
    double *colw = calloc((size_t)ncol, sizeof *colw);
    int *numeric = calloc((size_t)ncol, sizeof *numeric);
    if (!colw || !numeric) {
        free(colw);
        free(numeric);
        return 0.0;
    }
    hn_font body = {font_size, 0}, head = {font_size, 1};
    double padx = 0, pady = 0, rowh = 0, total = 0;
    /* Measure at the requested size; shrink (a few passes) until it fits. */
    for (int pass = 0; pass < 4; pass++) {
        padx = body.size * 0.6;
        pady = body.size * 0.25;
        rowh = 0;
        total = 0;
        for (int c = 0; c < ncol; c++) {
            colw[c] = 0;
            numeric[c] = nrow > 1;
            for (int r = 0; r < nrow; r++) {
                double w, h;
                hn_text_size(cr, cell[r * ncol + c], r == 0 ? head : body, &w, &h);
                colw[c] = fmax(colw[c], w + 2 * padx);
                rowh = fmax(rowh, h + 2 * pady);
                if (r > 0 && !is_number(cell[r * ncol + c]))
                    numeric[c] = 0;
            }
            total += colw[c];
        }
        if (total <= max_w || max_w <= 0)
            break;
        body.size = head.size = body.size * max_w / total * 0.98;
    }
    cairo_save(cr);
    set_rgb(cr, HN_COLOR_TEXT);
    for (int r = 0; r < nrow; r++) {
        double cx = x, cy = y + r * rowh;
        for (int c = 0; c < ncol; c++) {
            const char *s = cell[r * ncol + c];
            if (s && numeric[c]) /* numbers and their header align right */
                hn_text_draw(cr, s, r == 0 ? head : body, HN_COLOR_TEXT, cx + colw[c] - padx,
                             cy + pady, HN_ANCHOR_TOP_RIGHT, 0.0);
            else if (s)
                hn_text_draw(cr, s, r == 0 ? head : body, HN_COLOR_TEXT, cx + padx, cy + pady,
                             HN_ANCHOR_TOP_LEFT, 0.0);
            cx += colw[c];
        }
    }
    /* rules: above and below the header, and at the bottom */
    cairo_set_line_width(cr, 0.8);
    double ys[3] = {y, y + rowh, y + nrow * rowh};
    for (int i = 0; i < 3; i++) {
        cairo_move_to(cr, x, ys[i]);
        cairo_line_to(cr, x + total, ys[i]);
        cairo_stroke(cr);
        cairo_set_line_width(cr, 0.5);
    }
    cairo_restore(cr);
    free(colw);
    free(numeric);
    return nrow * rowh;
}
