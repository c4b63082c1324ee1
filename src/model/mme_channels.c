/* mme_channels.c - the simulation's channels as ISO-MME channels, the one
 * table (mme_channels.h). */
#include "model/mme_channels.h"

/*
 * Simulation column -> ISO-MME channel. Each code's parts and their sources
 * (isomme.h, CHANNEL CODES, gives the tables):
 *  [0] test object 1: RED B "1..9: vehicle n, also used to code several
 *      individual test objects in special setups" - the test's one test
 *      object, named in the test file ("Name of test object 1"). Not D
 *      (dummy as an impactor); S (sled: transducers on the sled itself)
 *      for the sled's acceleration alone, where import-mme and the seat
 *      test's pulse reader look for it (??SLED??????ACX?).
 *  [1] position 0: RED B "undefined" - a simulated sled seat is none of the
 *      vehicle seat positions 1..9, A..Z.
 *  [2..5] main location: HEAD, NECK, THSP (thoracic spine), NICR ("NIC, rear
 *      impact"), NKMC ("Nkm criterion") from RED B; 2HRT where RED B has no
 *      code (RED B: a main location beginning with '2' is a laboratory ID
 *      code): head relative to T1.
 *  [6..7] fine location 1: CG (centre of gravity), UP (upper), 01 (RED B
 *      "1."): T1 is THSP + 01 as in public THOR channel lists
 *      (THSP0100T3ACXC "T1 X acceleration", 11THSP0100THAVYA T1 angular
 *      velocity) and as Dynasaur numbers T8, T12 (THSP08, THSP12).
 *  [10..11] fine location 3 (the dummy or human model): 00 "not defined".
 *      RED B's human-model codes VF, VH, VM are 5th-percentile female,
 *      50th- and 95th-percentile male whole-body models; none is a 35th-
 *      percentile female head-neck model.
 *  [12..14] dimension and direction in SAE J211 axes (x forward, y right,
 *      z down; +Y rotation rearward = extension), as the sled frame S.
 *  [15] filter class 0 "unfiltered" for the model's raw outputs; A (CFC 1000)
 *      and B (CFC 600) for the upper-neck loads the simulator filtered at
 *      those classes (docs/model.md §10.4); D (CFC 60) for NIC, which is
 *      computed from CFC 60 accelerations.
 *
 * Upper-neck loads: the simulator's upper_neck_* columns are the load of the
 * neck on the head at OC in the head's frame, Fz > 0 tension, My > 0 flexion
 * (README, SAE J211-1 / J1733 upper-neck polarity): they go over unchanged.
 */
typedef struct mme_channel {
    hn_channel_id channel; /* the simulation column (model/channels.h) */
    const char *code;
    const char *unit; /* the column's unit as ISO-MME writes it (RED B default units' notation) */
    const char *name; /* "Name of the channel" */
    const char *cfc;  /* "Channel frequency class" (NOVALUE: unfiltered) */
    const char *note; /* "Comments": what the channel is */
} mme_channel;

static const mme_channel CHANNELS[] = {
    {HN_CH_HEAD_AX, "10HEADCG0000ACX0", "m/(s*s)", "Head CG acceleration X", "NOVALUE",
     "absolute acceleration of the head CG along the sled frame's x axis (horizontal, forward), "
     "not along the head's own x axis; unfiltered"},
    {HN_CH_OC_AX, "10NECKUP0000ACX0", "m/(s*s)", "Upper neck (OC) acceleration X", "NOVALUE",
     "absolute acceleration of the head at the occipital condyles along the sled "
     "frame's x axis (the head x acceleration of NIC)"},
    {HN_CH_T1_AX, "10THSP010000ACX0", "m/(s*s)", "T1 acceleration X", "NOVALUE",
     "absolute acceleration of the T1 accelerometer origin along the sled frame's x axis"},
    {HN_CH_HEAD_THETA, "10HEADCG0000ANY0", "deg", "Head angle Y", "NOVALUE",
     "head rotation about y in the sled frame from t = 0, positive rearward (extension)"},
    {HN_CH_T1_THETA, "10THSP010000ANY0", "deg", "T1 angle Y", "NOVALUE",
     "T1 rotation about y in the sled frame from t = 0, positive rearward (extension)"},
    {HN_CH_HEAD_REL_T1, "102HRT000000ANY0", "deg", "Head angle relative to T1 Y", "NOVALUE",
     "head rotation relative to T1 from t = 0, positive rearward (extension); no "
     "RED B code: laboratory-specific main location 2HRT (head relative to T1)"},
    {HN_CH_HEAD_X, "10HEADCG0000DSX0", "mm", "Head CG displacement X", "NOVALUE",
     "head CG displacement relative to the sled and to t = 0, sled frame x (forward)"},
    {HN_CH_HEAD_Z, "10HEADCG0000DSZ0", "mm", "Head CG displacement Z", "NOVALUE",
     "head CG displacement relative to the sled and to t = 0, sled frame z (down)"},
    {HN_CH_HEAD_X_REL_T1, "102HRT000000DSX0", "mm", "Head CG displacement relative to T1 X",
     "NOVALUE",
     "head CG x minus T1 x (sled frame, from t = 0); no RED B code: laboratory-specific "
     "main location 2HRT (head relative to T1)"},
    {HN_CH_T1_X, "10THSP010000DSX0", "mm", "T1 displacement X", "NOVALUE",
     "T1 anatomical centre displacement relative to the sled and to t = 0, sled frame x"},
    {HN_CH_T1_Z, "10THSP010000DSZ0", "mm", "T1 displacement Z", "NOVALUE",
     "T1 anatomical centre displacement relative to the sled and to t = 0, sled frame z (down)"},
    {HN_CH_UPPER_NECK_FX, "10NECKUP0000FOX0", "N", "Upper neck shear force X", "NOVALUE",
     "load on the head at the occipital condyles, head frame, SAE J211 upper-neck polarity"},
    {HN_CH_UPPER_NECK_FZ, "10NECKUP0000FOZ0", "N", "Upper neck axial force Z", "NOVALUE",
     "load on the head at the occipital condyles, head frame, SAE J211 polarity (Fz > 0 tension)"},
    {HN_CH_UPPER_NECK_MY, "10NECKUP0000MOY0", "Nm", "Upper neck moment Y", "NOVALUE",
     "moment on the head at the occipital condyles, SAE J211 polarity (My > 0 flexion)"},
    {HN_CH_UPPER_NECK_FX_CFC1000, "10NECKUP0000FOXA", "N", "Upper neck shear force X", "1000",
     "as 10NECKUP0000FOX0, filtered at CFC 1000 (SAE J211-1 neck forces)"},
    {HN_CH_UPPER_NECK_FZ_CFC1000, "10NECKUP0000FOZA", "N", "Upper neck axial force Z", "1000",
     "as 10NECKUP0000FOZ0, filtered at CFC 1000 (SAE J211-1 neck forces)"},
    {HN_CH_UPPER_NECK_MY_CFC600, "10NECKUP0000MOYB", "Nm", "Upper neck moment Y", "600",
     "as 10NECKUP0000MOY0, filtered at CFC 600 (SAE J211-1 neck moments)"},
    {HN_CH_NIC, "10NICR000000000D", "m*m/(s*s)", "NIC", "60",
     "NIC(t) = 0.2 m a_rel + v_rel^2 as UNECE GTR 7 / Euro NCAP define it: T1 x minus head CG "
     "x acceleration, each along its own body-fixed x axis, both CFC 60 (filter class D)"},
    {HN_CH_NKM, "10NKMC0000000000", "1", "Nkm", "NOVALUE",
     "Nkm(t) in the quadrant the upper-neck load lies in, from the CFC 1000 shear force and "
     "CFC 600 moment, with the run's intercepts (the simulation CSV's header names them)"},
    {HN_CH_SLED_AX, "S0SLED000000ACX0", "m/(s*s)", "Sled acceleration X", "NOVALUE",
     "the sled's acceleration along its rails, forward positive: the run's input, from which "
     "NIC's T0 is taken; test object S (RED B: transducers on the sled itself)"},
};
#define NCHANNELS ((int)(sizeof CHANNELS / sizeof *CHANNELS))

int hn_mme_channels(hn_mme_export_channel *out, int max)
{
    int n = 0;
    for (; n < NCHANNELS && n < max; n++) {
        const mme_channel *c = &CHANNELS[n];
        out[n] = (hn_mme_export_channel){.column = hn_channel_name(c->channel),
                                         .code = c->code,
                                         .unit = c->unit,
                                         .name = c->name,
                                         .cfc = c->cfc,
                                         .note = c->note};
    }
    return n;
}
