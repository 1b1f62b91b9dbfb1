/* cli_response.c - `trainsim response`: the dynamic wheel loads of a
 * vehicle's body over a vertical track profile, at a constant speed or
 * along a run of a train. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli_dynamics.h"

static const char response_usage[] =
	"Usage: trainsim response --vehicle ID --speed V PROFILE [--distance D]\n"
	"                         [--model 1dof|2dof] [--json] [--csv FILE]\n"
	"       trainsim response --route FILE [--reverse] --train SPEC [--vehicle ID] PROFILE\n"
	"                         [--from KM] [--to KM] [--bin L] [--model 1dof|2dof]\n"
	"                         [--json] [--csv FILE]\n"
	"The dynamic wheel loads of a vehicle's suspended body (seed 7.4.2, 7.4.3)\n"
	"over a vertical track profile, integrated with CVODE while the wheelsets\n"
	"follow the profile: the contact forces Q from the seed's wheelset equations\n"
	"(heights measured up), including the wheelset's acceleration\n"
	"m_w (z_t'' v^2 + z_t' a), their extremes, the dynamic factor Q_max / Q_static,\n"
	"the body's largest acceleration (ride) and where a wheel would lose contact\n"
	"(Q <= 0; the model no longer holds there).\n"
	"\n"
	"PROFILE is one of\n"
	"  --sine A,L             a sine of amplitude A and wavelength L\n"
	"  --dip L,D[,AT]         a cosine dip of length L and depth D starting at AT\n"
	"                         (default 20 m; along a run AT is needed)\n"
	"  --profile FILE         a CSV profile with a header naming its units\n"
	"                         (position_m,z_mm; see docs/FORMATS.md), read as a\n"
	"                         natural cubic spline\n"
	"  --random low|high      a random profile from the ORE B176 vertical-\n"
	"                         irregularity spectrum (Claus & Schiehlen 1998), low or\n"
	"                         high disturbance: harmonics with random phases\n"
	"    --seed N             the phases' seed (default 1)\n"
	"    --wavelengths L1,L2  the band (default 1m,120m); along a run the profile\n"
	"                         spans the run's whole way, the same for every\n"
	"                         --from and --to\n"
	"\n"
	"At a constant speed (--speed V): the front wheelset runs from 0 (from where\n"
	"the rear wheelset meets a CSV profile) for --distance D (default 50\n"
	"wavelengths of a sine, 200 m over a dip, 1 km over a random profile, to the\n"
	"end of a CSV profile).\n"
	"\n"
	"Along a run (--route FILE --train SPEC): the train runs as `trainsim run`\n"
	"does; the vehicle is --vehicle ID (or the first vehicle of the train with a\n"
	"suspension block), placed in the train, and its body is integrated from\n"
	"the first stop at rest over the profile met at the run's s(t), v(t), a(t).\n"
	"  --reverse              the route run the other way (as `trainsim run --reverse`)\n"
	"  --from KM, --to KM     the stretch reported (default the whole run, within\n"
	"                         a CSV profile)\n"
	"  --bin L                loads per stretch of L (default 1000 m), edges at\n"
	"                         whole multiples of L: Q max and min with where, the\n"
	"                         dynamic factor, the largest body acceleration, the\n"
	"                         first loss of contact, the speeds\n"
	"  --mass-model, --rtol, --min-start-acceleration, --adhesion, --tractive-effort,\n"
	"  --curve-model, --exact-gradient   as for `trainsim run`: they act on the run\n"
	"\n"
	"Which options apply: --stock, --gravity (the static loads), --model, --csv\n"
	"and --json to both modes; --distance at a constant speed; --train, --from,\n"
	"--to, --bin and the run's options above along a run; --seed and\n"
	"--wavelengths to --random.  An option that does not apply (those of\n"
	"`trainsim excite` among them) is refused (exit 2).\n"
	"\n"
	"  --model 1dof|2dof      the body's share on one wheelset (default) or the\n"
	"                         bounce-pitch body on two\n"
	"  --csv FILE             the time history: Q(t), the profile under the\n"
	"                         wheelsets, the body's displacement and acceleration\n"
	"  --json                 the results as one JSON object\n";

/* The profile asked for, built for wheelset positions [lo, hi]; *tab is
 * what the caller frees. */
struct built {
	struct ts_track_profile zt;
	struct ts_zt_table *tab;
	struct ts_zt_random_info info;
	double tab_from, tab_to;
};

static int build_profile(const struct cli_dyn *a, double lo, double hi, struct built *b,
			 struct ts_err *e)
{
	memset(b, 0, sizeof *b);
	b->zt = a->zt;
	if (a->profile) {
		if (ts_zt_table_load(a->profile, &b->tab, e))
			return cli_fail(e);
	} else if (a->psd) {
		struct ts_zt_random_opts ro = {a->psd, a->lambda_min, a->lambda_max,
					       (uint64_t)a->seed, lo, hi};
		if (ts_zt_random(&ro, &b->tab, &b->info, e))
			return cli_fail(e);
	}
	if (b->tab) {
		b->zt.table = b->tab;
		ts_zt_table_range(b->tab, &b->tab_from, &b->tab_to);
	}
	return 0;
}

static void describe_profile(struct ts_buf *o, struct ts_json *j, const struct cli_dyn *a,
			     const struct built *b)
{
	const struct ts_track_profile *p = &b->zt;
	if (j) {
		ts_json_open(j, "profile", '{');
		if (a->profile) {
			ts_json_str(j, "kind", "csv");
			ts_json_str(j, "file", a->profile);
			ts_json_int(j, "points", (long)ts_zt_table_size(b->tab));
			ts_json_num(j, "from_m", b->tab_from);
			ts_json_num(j, "to_m", b->tab_to);
		} else if (a->psd) {
			ts_json_str(j, "kind", "random");
			ts_json_str(j, "spectrum", a->psd->name);
			ts_json_int(j, "seed", (long)a->seed);
			ts_json_num(j, "wavelength_min_m", a->lambda_min);
			ts_json_num(j, "wavelength_max_m", a->lambda_max);
			ts_json_num(j, "sigma_mm", sqrt(b->info.variance_m2) * 1000);
			ts_json_int(j, "harmonics", (long)b->info.nharmonics);
			ts_json_num(j, "period_m", b->info.period_m);
		} else if (p->kind == TS_ZT_SINE) {
			ts_json_str(j, "kind", "sine");
			ts_json_num(j, "amplitude_mm", p->amplitude_m * 1000);
			ts_json_num(j, "wavelength_m", p->wavelength_m);
		} else {
			ts_json_str(j, "kind", "dip");
			ts_json_num(j, "length_m", p->dip_length_m);
			ts_json_num(j, "depth_mm", p->dip_depth_m * 1000);
			ts_json_num(j, "at_m", p->dip_at_m);
		}
		ts_json_close(j, '}');
		return;
	}
	if (a->profile)
		ts_buf_printf(o, "profile        %s: %zu points from %.3f to %.3f km (natural cubic "
				 "spline)\n", a->profile, ts_zt_table_size(b->tab), b->tab_from / 1000,
			      b->tab_to / 1000);
	else if (a->psd)
		ts_buf_printf(o, "profile        random, %s, seed %llu, wavelengths %g-%g m: "
				 "sigma %.3f mm\n", a->psd->name, a->seed, a->lambda_min,
			      a->lambda_max, sqrt(b->info.variance_m2) * 1000);
	else if (p->kind == TS_ZT_SINE)
		ts_buf_printf(o, "profile        sine of amplitude %.3f mm, wavelength %.3f m\n",
			      p->amplitude_m * 1000, p->wavelength_m);
	else
		ts_buf_printf(o, "profile        cosine dip %.3f m long, %.3f mm deep, at %.3f km\n",
			      p->dip_length_m, p->dip_depth_m * 1000, p->dip_at_m / 1000);
}

/* `trainsim excite`'s own options, refused by `trainsim response` */
static int refuse_excite(const struct cli_dyn *a)
{
	static const int excite[] = {OPT_SLEEPER, OPT_WAVELENGTH, OPT_MODE_F, OPT_BAND};
	for (size_t i = 0; i < sizeof excite / sizeof excite[0]; i++)
		if (cli_given(&a->c, excite[i]))
			return cli_usage("response", "--%s does not apply to response; it applies to "
						     "`trainsim excite`", cli_option_name(cli_dyn_options, excite[i]));
	return 0;
}

/* The checks both modes share. */
static int response_check(const struct cli_dyn *a)
{
	if (a->nzt == 0)
		return cli_usage("response", "missing the track profile (--sine A,L, --dip L,D, "
					     "--profile FILE or --random low|high)");
	if (a->nzt > 1)
		return cli_usage("response", "give one track profile (--sine, --dip, --profile or "
					     "--random), not %d", a->nzt);
	if ((a->seed_given || a->band_given) && !a->psd)
		return cli_usage("response", "--%s belongs to --random", a->seed_given ? "seed"
										 : "wavelengths");
	return refuse_excite(a);
}

static int response_const(struct cli_dyn *a)
{
	const char *cmd = "response";
	if (!a->vehicle)
		return cli_usage(cmd, "missing --vehicle ID");
	if (isnan(a->speed))
		return cli_usage(cmd, "missing --speed V (or --route FILE for a run)");
	if (a->c.train_spec || !isnan(a->from) || !isnan(a->to))
		return cli_usage(cmd, "--%s belongs to a run (--route FILE)",
				 a->c.train_spec ? "train" : !isnan(a->from) ? "from" : "to");
	/* the options of the run's train and of its stretches */
	static const int run[] = {OPT_BIN, OPT_MASS_MODEL, OPT_RTOL, OPT_MIN_START_ACCEL,
				  OPT_ADHESION, OPT_CURVE_MODEL,
				  OPT_EXACT_GRADIENT, OPT_TRACTIVE_EFFORT};
	for (size_t i = 0; i < sizeof run / sizeof run[0]; i++)
		if (cli_given(&a->c, run[i]))
			return cli_usage(cmd, "--%s does not apply at a constant speed (--speed); it "
					      "applies along a run (--route)", cli_option_name(cli_dyn_options, run[i]));
	struct ts_err e;
	ts_err_init(&e);
	struct ts_stock *st = cli_stock_open(&a->c, &e);
	const struct ts_vehicle *v;
	struct ts_response r;
	struct ts_buf trace = TS_BUF_INIT, b = TS_BUF_INIT;
	struct built pr;
	memset(&pr, 0, sizeof pr);
	int rc = 0;
	if (!st || ts_stock_find(st, a->vehicle, &v, &e) ||
	    (!v->suspension.present &&
	     ts_err_set(&e, TS_ERR_INPUT, "%s: vehicle '%s' has no suspension block (body_mass, "
					  "pitch_inertia, unsprung_mass, front, rear)", v->file,
			a->vehicle))) {
		rc = cli_fail(&e);
		goto done;
	}
	double wheelbase = v->suspension.L1_m + v->suspension.L2_m, from = 0;
	if (a->distance == 0)
		a->distance = a->zt.kind == TS_ZT_SINE ? 50 * a->zt.wavelength_m
			      : a->psd ? 1000 : 200;
	if ((rc = build_profile(a, -wheelbase, a->distance, &pr, &e)))
		goto done;
	if (a->profile) {
		/* from where the rear wheelset meets the profile to its end */
		from = pr.tab_from + wheelbase;
		double room = pr.tab_to - from;
		if (!(room > 0)) {
			ts_err_set(&e, TS_ERR_INPUT, "%s: the profile (%.3f m) is shorter than the "
						     "vehicle's wheelbase (%.3f m)", a->profile,
				   pr.tab_to - pr.tab_from, wheelbase);
			rc = cli_fail(&e);
			goto done;
		}
		if (!a->distance_given)
			a->distance = room;
		else if (a->distance > room * (1 + 1e-12)) {
			ts_err_set(&e, TS_ERR_INPUT, "%s: the profile ends at %.3f km; --distance %g m "
						     "would run the front wheelset to %.3f km", a->profile,
				   pr.tab_to / 1000, a->distance, (from + a->distance) / 1000);
			rc = cli_fail(&e);
			goto done;
		}
	}
	if (ts_dyn_respond(&v->suspension, a->dof2 ? TS_DOF_2 : TS_DOF_1, a->c.phys.gravity_mps2,
			   a->speed, from, a->distance, &pr.zt, &r, a->csv ? &trace : NULL, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	int nw = a->dof2 ? 2 : 1;
	if (a->c.json) {
		struct ts_json j;
		ts_json_init(&j, &b);
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "vehicle", a->vehicle);
		ts_json_str(&j, "model", a->dof2 ? "2dof" : "1dof");
		ts_json_num(&j, "speed_kmh", ts_kmh(a->speed));
		ts_json_num(&j, "from_m", from);
		ts_json_num(&j, "distance_m", a->distance);
		describe_profile(NULL, &j, a, &pr);
		for (int i = 0; i < nw; i++) {
			char k[40];
			snprintf(k, sizeof k, "q%d_static_kn", i + 1);
			ts_json_num(&j, k, r.q_static_N[i] / 1000);
			snprintf(k, sizeof k, "q%d_max_kn", i + 1);
			ts_json_num(&j, k, r.q_max_N[i] / 1000);
			snprintf(k, sizeof k, "q%d_min_kn", i + 1);
			ts_json_num(&j, k, r.q_min_N[i] / 1000);
		}
		ts_json_num(&j, "dynamic_factor", r.dynamic_factor);
		ts_json_num(&j, "body_amplitude_m", r.body_amplitude_m);
		ts_json_num(&j, "body_acceleration_max_mps2", r.body_acc_max_mps2);
		ts_json_bool(&j, "contact_lost", r.contact_lost);
		if (r.contact_lost)
			ts_json_num(&j, "contact_lost_at_m", r.contact_lost_at_m);
		ts_json_int(&j, "integrator_steps", r.steps);
		ts_json_close(&j, '}');
	} else {
		describe_profile(&b, NULL, a, &pr);
		for (int i = 0; i < nw; i++)
			ts_buf_printf(&b, "wheelset %d   static %.2f kN, max %.2f kN, min %.2f kN\n", i + 1,
				      r.q_static_N[i] / 1000, r.q_max_N[i] / 1000, r.q_min_N[i] / 1000);
		ts_buf_printf(&b, "dynamic factor %.4f\n", r.dynamic_factor);
		if (a->zt.kind == TS_ZT_SINE)
			ts_buf_printf(&b, "body amplitude %.4f mm (steady)\n", r.body_amplitude_m * 1000);
		ts_buf_printf(&b, "body acceleration up to %.3f m/s2\n", r.body_acc_max_mps2);
		if (r.contact_lost)
			ts_buf_printf(&b, "contact lost at %.2f m\n", r.contact_lost_at_m);
	}
	if (a->csv && cli_write(&trace, a->csv, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	rc = cli_stdout(&b);
done:
	ts_zt_table_free(pr.tab);
	ts_buf_release(&trace);
	ts_buf_release(&b);
	ts_stock_free(st);
	return rc;
}

/* the loads over a stretch of a run over @rt, its ends also in the route
 * file's chainage (from before to in running order, so decreasing when
 * reversed) */
static void json_loads(struct ts_json *j, const char *key, const struct ts_route *rt,
		       const struct ts_dyn_loads *l)
{
	ts_json_open(j, key, '{');
	ts_json_num(j, "from_m", l->from_m);
	ts_json_num(j, "to_m", l->to_m);
	ts_json_num(j, "from_chainage_m", ts_route_chainage(rt, l->from_m));
	ts_json_num(j, "to_chainage_m", ts_route_chainage(rt, l->to_m));
	if (l->samples) {
		ts_json_num(j, "speed_min_kmh", ts_kmh(l->v_min_mps));
		ts_json_num(j, "speed_max_kmh", ts_kmh(l->v_max_mps));
		ts_json_num(j, "q_max_kn", l->q_max_N / 1000);
		ts_json_int(j, "q_max_wheelset", l->q_max_wheelset);
		ts_json_num(j, "q_max_at_m", l->q_max_at_m);
		ts_json_num(j, "q_min_kn", l->q_min_N / 1000);
		ts_json_int(j, "q_min_wheelset", l->q_min_wheelset);
		ts_json_num(j, "q_min_at_m", l->q_min_at_m);
		ts_json_num(j, "dynamic_factor", l->dynamic_factor);
		ts_json_num(j, "body_acceleration_max_mps2", l->acc_max_mps2);
		ts_json_num(j, "body_acceleration_at_m", l->acc_max_at_m);
		ts_json_bool(j, "contact_lost", l->contact_lost);
		if (l->contact_lost) {
			ts_json_int(j, "contact_lost_wheelset", l->contact_lost_wheelset);
			ts_json_num(j, "contact_lost_at_m", l->contact_lost_at_m);
		}
	}
	ts_json_int(j, "samples", l->samples);
	ts_json_close(j, '}');
}

static void text_loads(struct ts_buf *b, const char *label, const struct ts_dyn_loads *l)
{
	if (label)
		ts_buf_printf(b, "%-17s", label);
	else
		ts_buf_printf(b, "%7.3f - %7.3f ", l->from_m / 1000, l->to_m / 1000);
	if (!l->samples) {
		ts_buf_printf(b, "  (no wheelset on it)\n");
		return;
	}
	char lost[32];
	if (l->contact_lost)
		snprintf(lost, sizeof lost, "%9.3f (%d)", l->contact_lost_at_m / 1000,
			 l->contact_lost_wheelset);
	else
		snprintf(lost, sizeof lost, "%9s", "-");
	ts_buf_printf(b, "%6.1f %6.1f %8.2f (%d) %8.3f %8.2f (%d) %8.3f %7.4f %7.3f %8.3f %s\n",
		      ts_kmh(l->v_min_mps), ts_kmh(l->v_max_mps), l->q_max_N / 1000, l->q_max_wheelset,
		      l->q_max_at_m / 1000, l->q_min_N / 1000, l->q_min_wheelset,
		      l->q_min_at_m / 1000, l->dynamic_factor, l->acc_max_mps2,
		      l->acc_max_at_m / 1000, lost);
}

/* The vehicle of a run: --vehicle, or the train's first with a suspension
 * block, into *@veh, and the length of the train ahead of it into *@ahead;
 * 0, or a message printed and its exit status. */
static int run_vehicle(const struct cli_dyn *a, const struct ts_train *t,
		       const struct ts_vehicle **veh, double *ahead, struct ts_err *e)
{
	size_t g;
	*ahead = 0;
	if (!ts_train_find(t, a->vehicle, &g, ahead)) {
		if (a->vehicle)
			return cli_usage("response", "vehicle '%s' is not in train '%s'", a->vehicle,
					 t->spec);
		ts_err_set(e, TS_ERR_INPUT, "no vehicle of train '%s' has a suspension block "
					    "(body_mass, pitch_inertia, unsprung_mass, front, rear)",
			   t->spec);
		return cli_fail(e);
	}
	*veh = t->groups[g].v;
	return 0;
}

/* The loads of a run into @b, as JSON (--json) or text. */
static void run_report(struct ts_buf *b, const struct cli_dyn *a, const struct ts_route *rt,
		       const struct ts_train *t, const struct ts_vehicle *veh, double behind,
		       const struct built *pr, const struct ts_dyn_course_result *cr)
{
	int nw = a->dof2 ? 2 : 1;
	if (a->c.json) {
		struct ts_json j;
		ts_json_init(&j, b);
		ts_json_open(&j, NULL, '{');
		ts_json_str(&j, "route", rt->name);
		ts_report_direction(&j, rt);
		ts_json_str(&j, "train", t->spec);
		ts_json_str(&j, "vehicle", veh->id);
		ts_json_str(&j, "model", a->dof2 ? "2dof" : "1dof");
		ts_json_num(&j, "front_wheelset_behind_head_m", behind);
		describe_profile(NULL, &j, a, pr);
		for (int i = 0; i < nw; i++) {
			char k[40];
			snprintf(k, sizeof k, "q%d_static_kn", i + 1);
			ts_json_num(&j, k, cr->q_static_N[i] / 1000);
		}
		ts_json_num(&j, "bin_m", a->bin);
		json_loads(&j, "overall", rt, &cr->all);
		ts_json_open(&j, "stretches", '[');
		for (size_t k = 0; k < cr->nbins; k++)
			json_loads(&j, NULL, rt, &cr->bins[k]);
		ts_json_close(&j, ']');
		ts_json_int(&j, "samples", cr->samples);
		ts_json_int(&j, "integrator_steps", cr->steps);
		ts_json_close(&j, '}');
	} else {
		ts_buf_printf(b, "route          %s\n", rt->name);
		if (rt->reversed)
			ts_buf_printf(b, "direction      reverse (positions: the reversed chainage, "
				      "%.3f km - the route's)\n", rt->length_m / 1000);
		ts_buf_printf(b, "train          %s\n", t->spec);
		ts_buf_printf(b, "vehicle        %s, %s model, front wheelset %.2f m behind the "
				  "head\n", veh->id, a->dof2 ? "2-DOF" : "1-DOF", behind);
		describe_profile(b, NULL, a, pr);
		ts_buf_printf(b, "static loads   %.2f kN", cr->q_static_N[0] / 1000);
		if (nw > 1)
			ts_buf_printf(b, " (1), %.2f kN (2)", cr->q_static_N[1] / 1000);
		ts_buf_printf(b, "\n\n%-17s%6s %6s %12s %8s %12s %8s %7s %7s %8s %s\n", "stretch km",
			      "v min", "v max", "Q max kN ws", "at km", "Q min kN ws", "at km", "factor",
			      "acc", "at km", "contact lost km");
		for (size_t k = 0; k < cr->nbins; k++)
			text_loads(b, NULL, &cr->bins[k]);
		text_loads(b, "all", &cr->all);
		ts_buf_printf(b, "(speeds km/h, body acceleration m/s2 at its centre; ws: wheelset)\n");
	}
}

static int response_run(struct cli_dyn *a)
{
	const char *cmd = "response";
	if (!a->c.train_spec)
		return cli_usage(cmd, "missing --train SPEC (a run needs a train)");
	if (!isnan(a->speed) || a->distance_given)
		return cli_usage(cmd, "--%s belongs to a constant speed, not a run (--route)",
				 !isnan(a->speed) ? "speed" : "distance");
	if (a->zt.kind == TS_ZT_DIP && !a->dip_at_given)
		return cli_usage(cmd, "along a run --dip needs its place: --dip L,D,AT");
	if (!isnan(a->from) && !isnan(a->to) && !(a->to > a->from))
		return cli_usage(cmd, "--to must be beyond --from");
	struct ts_err e;
	ts_err_init(&e);
	struct ts_route *rt = NULL;
	struct ts_stock *stock = NULL;
	struct ts_train *t = NULL;
	struct ts_sim *sim = NULL;
	struct ts_sim_result res;
	memset(&res, 0, sizeof res);
	struct ts_dyn_course_result cr;
	memset(&cr, 0, sizeof cr);
	struct built pr;
	memset(&pr, 0, sizeof pr);
	struct ts_buf trace = TS_BUF_INIT, b = TS_BUF_INIT;
	int rc = 0;
	a->so.phys = a->c.phys;
	a->so.record = 1;
	if (cli_route_open(&a->c, a->route, &rt, &e) || !(stock = cli_stock_open(&a->c, &e)) ||
	    ts_train_build(stock, a->c.train_spec, &t, &e) || ts_sim_new(rt, t, &a->so, &sim, &e) ||
	    ts_sim_run(sim, &res, &e)) {
		if (!e.status)
			ts_err_set(&e, TS_ERR_NOMEM, "out of memory");
		rc = cli_fail(&e);
		goto done;
	}
	/* the vehicle, and how far its front wheelset is behind the head */
	const struct ts_vehicle *veh = NULL;
	double ahead;
	if ((rc = run_vehicle(a, t, &veh, &ahead, &e)))
		goto done;
	const struct ts_suspension *su = &veh->suspension;
	if (!su->present) {
		ts_err_set(&e, TS_ERR_INPUT, "%s: vehicle '%s' has no suspension block (body_mass, "
					     "pitch_inertia, unsprung_mass, front, rear)", veh->file,
			   veh->id);
		rc = cli_fail(&e);
		goto done;
	}
	double behind = ahead + veh->length_m / 2 - su->L1_m, wheelbase = su->L1_m + su->L2_m;
	double first = rt->stops[0].at_m, last = rt->stops[rt->nstops - 1].at_m;
	double from = isnan(a->from) ? first : a->from, to = isnan(a->to) ? last : a->to;
	if (!(from >= first && to <= last * (1 + 1e-12) && to > from)) {
		rc = cli_usage(cmd, "--from %.3f km and --to %.3f km must lie within the run, "
				    "%.3f to %.3f km", from / 1000, to / 1000, first / 1000,
			       last / 1000);
		goto done;
	}
	const struct ts_trace_row *tr = res.trace;
	size_t n = res.ntrace;
	/* the wheelsets' whole way, whatever the stretch, so that a random
	 * profile is the same for every --from and --to of a run */
	double lo = tr[0].s_m - behind - wheelbase, hi = tr[n - 1].s_m - behind;
	if ((rc = build_profile(a, lo, fmax(hi, lo), &pr, &e)))
		goto done;
	if (a->profile) {
		/* within the profile: a stretch beyond it would be the spline's straight ends */
		if (isnan(a->from))
			from = fmax(from, pr.tab_from);
		if (isnan(a->to))
			to = fmin(to, pr.tab_to);
		if (!(from >= pr.tab_from && to <= pr.tab_to && to > from)) {
			ts_err_set(&e, TS_ERR_INPUT, "%s: the profile covers %.3f to %.3f km, not the "
						     "stretch %.3f to %.3f km", a->profile,
				   pr.tab_from / 1000, pr.tab_to / 1000, from / 1000, to / 1000);
			rc = cli_fail(&e);
			goto done;
		}
	}
	struct ts_dyn_course_opts co = {a->dof2 ? TS_DOF_2 : TS_DOF_1, a->c.phys.gravity_mps2,
					behind, from, to, a->bin};
	if (ts_dyn_course(su, &co, tr, n, &pr.zt, &cr, a->csv ? &trace : NULL, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	run_report(&b, a, rt, t, veh, behind, &pr, &cr);
	if (a->csv && cli_write(&trace, a->csv, &e)) {
		rc = cli_fail(&e);
		goto done;
	}
	rc = cli_stdout(&b);
done:
	ts_dyn_course_release(&cr);
	ts_zt_table_free(pr.tab);
	ts_buf_release(&trace);
	ts_buf_release(&b);
	ts_sim_result_release(&res);
	ts_sim_free(sim);
	ts_train_free(t);
	ts_stock_free(stock);
	ts_route_free(rt);
	return rc;
}

int cmd_response(int argc, char **argv)
{
	struct cli_dyn a;
	int rc = cli_dyn_parse("response", response_usage, argc, argv, &a);
	if (rc || a.c.help)
		return rc;
	if ((rc = response_check(&a)))
		return rc;
	return a.route ? response_run(&a) : response_const(&a);
}
