# The pipeline: valve cases -> valves -> FSI runs -> metrics -> report (issue 7).
# Included by the top-level Makefile (-include mk/*.mk), which defines BUILD, build, test, demo.
#
#   make valves [RES=coarse]          every params/valves/<case>.yaml at the RES's valve N
#   make fsi CASE=<case> RES=demo|coarse|paper
#   make metrics [RES=...]            metrics.yaml of every case whose FSI run is done
#   make report [RES=...]             out/report/report.md (+ .csv, PNGs) from those metrics
#   make sweep RES=...                every paper case through every stage, then the report;
#                                     `make -j2 sweep` runs two cases side by side, FSI_THREADS
#                                     (default 1) threads each; run it again after an interruption
#                                     and every run continues from its last checkpoint
#   make results RES=...              copy metrics, report, PNGs and provenance to results/<res>/
#   make sweep-status RES=...         one line per case: done / running at t = ... / stopped /
#                                     failed / waiting, and the time left for the whole sweep
#   make sweep|fsi|sweep-status ... SCHEDULER=slurm   the same on a Slurm cluster (mk/slurm.mk)
#   make pipeline-demo                one small case end to end (hooked into `make demo`)
#   make pipeline-help                the targets and variables
#
# One file target per case and stage, so `make -j` runs cases side by side and a cluster can
# run one target per job (e.g. `make out/runs/bicuspid_1.8d-paper/fsirun.done`):
#   out/vessels/<vessel>/vessel.yaml                  aortagen params/vessels/<vessel>.yaml
#   out/valves/<case>_N<N>/valve.yaml                 valvegen params/valves/<case>.yaml --N <N>
#   out/runs/<case>-<res>.run.yaml                    params/fsi/<res>.yaml with the case's names
#   out/runs/<case>-<res>/fsirun.done                 fsirun (stamp written on success only, so
#                                                     an interrupted run is not taken as done)
#   out/runs/<case>-<res>/metrics.yaml                valvemetrics --config params/metrics/...
#   $(REPORT_DIR)/report.md                           tools/report/make_report.py
# Nothing is recomputed when its inputs have not changed. The executables are order-only
# prerequisites (built when missing): rebuilding the code does not rerun days of FSI; force a
# stage with `make -B <target>` or by deleting its output.

PY ?= /usr/bin/python3
RES ?= coarse
# The paper's eleven valves (the sweep) and the inverse-design targets (params/valves/target_*:
# `make valves CASES="$(TARGET_CASES)"`) are separate lists.
PAPER_CASES := bicuspid_1.1d bicuspid_1.2d bicuspid_1.3d bicuspid_1.4d bicuspid_1.5d bicuspid_1.57d \
               bicuspid_1.7d bicuspid_1.8d bicuspid_less_bowl bicuspid_less_height bicuspid_less_bowl_height
TARGET_CASES := $(sort $(basename $(notdir $(wildcard params/valves/target_*.yaml))))
CASES ?= $(PAPER_CASES)
REPORT_DIR ?= out/report

VALVEGEN ?= $(BUILD)/valvegen/valvegen
FSIRUN ?= $(BUILD)/fsirun/fsirun
AORTAGEN ?= $(BUILD)/tools/aortagen/aortagen
VALVEMETRICS ?= $(BUILD)/tools/valvemetrics/valvemetrics

# Per resolution: valve N, vessel, metrics config. The FSI run files name their own valve and
# vessel folders (params/fsi/<res>.yaml); the valve folder names below must match them.
VALVE_N_demo ?= 96
VALVE_N_coarse ?= 192
VALVE_N_paper ?= 384
VESSEL_demo ?= idealized_straight
VESSEL_coarse ?= idealized_bent
VESSEL_paper ?= idealized_bent_paper
VESSEL_PARAMS_idealized_straight ?= params/vessels/idealized_straight.yaml
VESSEL_PARAMS_idealized_bent ?= params/vessels/idealized_bent.yaml
VESSEL_PARAMS_idealized_bent_paper ?= params/vessels/idealized_bent.yaml
VESSEL_ARGS_idealized_bent_paper ?= --spacing-cm 0.025
METRICS_CONFIG_demo ?= params/metrics/demo.yaml
METRICS_CONFIG_coarse ?= params/metrics/default.yaml
METRICS_CONFIG_paper ?= params/metrics/default.yaml
# The case the FSI run files are written for; its name (and _N<n> folder) is replaced by the
# case's own in out/runs/<case>-<res>.run.yaml.
FSI_TEMPLATE_CASE ?= bicuspid_1.57d
VALVEGEN_FLAGS ?= --overwrite
FSIRUN_FLAGS ?=
VALVEMETRICS_FLAGS ?=
# OpenMP threads of each FSI job: with make -jN, N jobs of FSI_THREADS threads each.
FSI_THREADS ?= 1
SWEEP_JOBS ?= 2

# The demo: adjust here (or on the command line) when the stages' CLIs settle.
DEMO_CASE ?= bicuspid_1.57d
DEMO_RES ?= demo
DEMO_REPORT_DIR ?= out/report/demo

ALL_RES := demo coarse paper
valve_dir = out/valves/$(1)_N$(VALVE_N_$(2))
run_dir = out/runs/$(1)-$(2)

.PHONY: valves fsi metrics report sweep sweep-status results pipeline-demo pipeline-help

# --- executables (order-only: built when missing) ------------------------------------------
$(VALVEGEN):
	cmake --build $(BUILD) --target valvegen
$(FSIRUN):
	cmake --build $(BUILD) --target fsirun
$(AORTAGEN):
	cmake --build $(BUILD) --target aortagen
$(VALVEMETRICS):
	cmake --build $(BUILD) --target valvemetrics

# --- vessels -------------------------------------------------------------------------------
define vessel_rule
out/vessels/$(1)/vessel.yaml: $(VESSEL_PARAMS_$(1)) | $(AORTAGEN)
	@mkdir -p $$(dir $$@)
	$(AORTAGEN) $(VESSEL_PARAMS_$(1)) $(VESSEL_ARGS_$(1)) -o out/vessels/$(1)
endef
$(foreach v,$(sort $(foreach r,$(ALL_RES),$(VESSEL_$(r)))),$(eval $(call vessel_rule,$(v))))

# --- valves: one rule per case and valve N ---------------------------------------------------
define valve_rule
out/valves/$(1)_N$(2)/valve.yaml: params/valves/$(1).yaml | $(VALVEGEN)
	@mkdir -p out/valves
	$(VALVEGEN) params/valves/$(1).yaml -o out/valves/$(1)_N$(2) --N $(2) $(VALVEGEN_FLAGS)
endef
$(foreach c,$(sort $(CASES) $(PAPER_CASES) $(TARGET_CASES)),$(foreach n,$(sort $(foreach r,$(ALL_RES),$(VALVE_N_$(r)))),$(eval $(call valve_rule,$(c),$(n)))))

# --- FSI runs: run file, run, metrics, per case and resolution --------------------------------
define run_rules
out/runs/$(1)-$(2).run.yaml: params/fsi/$(2).yaml
	@mkdir -p out/runs
	sed -e 's/$(subst .,\.,$(FSI_TEMPLATE_CASE))_N[0-9][0-9]*/$(1)_N$(VALVE_N_$(2))/g' \
	    -e 's/$(subst .,\.,$(FSI_TEMPLATE_CASE))/$(1)/g' $$< > $$@.tmp && mv $$@.tmp $$@

$(call run_dir,$(1),$(2))/fsirun.done: out/runs/$(1)-$(2).run.yaml $(call valve_dir,$(1),$(2))/valve.yaml \
    out/vessels/$(VESSEL_$(2))/vessel.yaml | $(FSIRUN)
	@mkdir -p $(call run_dir,$(1),$(2))
	@rm -f $$@
	bash tools/sweep/fsi_leg.sh $(FSIRUN) out/runs/$(1)-$(2).run.yaml $(call run_dir,$(1),$(2)) $(FSI_THREADS) $(FSIRUN_FLAGS)
	@test -s $(call run_dir,$(1),$(2))/series.csv || { echo "fsirun wrote no series.csv in $(call run_dir,$(1),$(2))"; exit 1; }
	@date -u +%FT%TZ > $$@

$(call run_dir,$(1),$(2))/metrics.yaml: $(call run_dir,$(1),$(2))/fsirun.done $(METRICS_CONFIG_$(2)) | $(VALVEMETRICS)
	$(VALVEMETRICS) $(call run_dir,$(1),$(2)) --config $(METRICS_CONFIG_$(2)) -o $$@ $(VALVEMETRICS_FLAGS)
endef
$(foreach c,$(sort $(CASES) $(PAPER_CASES)),$(foreach r,$(ALL_RES),$(eval $(call run_rules,$(c),$(r)))))

# --- the phony entry points --------------------------------------------------------------------
valves: $(foreach c,$(CASES),$(call valve_dir,$(c),$(RES))/valve.yaml)

# With SCHEDULER=slurm, fsi, sweep and sweep-status submit to and ask Slurm (mk/slurm.mk).
ifneq ($(SCHEDULER),slurm)
fsi:
	@test -n "$(CASE)" || { echo "make fsi: set CASE=<one of: $(CASES)> and RES=demo|coarse|paper"; exit 2; }
	$(MAKE) --no-print-directory $(call run_dir,$(CASE),$(RES))/fsirun.done
endif

# Metrics of every case whose run is done (runs nothing new).
DONE_RUNS = $(patsubst %/fsirun.done,%,$(wildcard $(foreach c,$(CASES),$(call run_dir,$(c),$(RES))/fsirun.done)))
metrics:
	@test -n "$(DONE_RUNS)" || echo "make metrics: no finished run for RES=$(RES) (make fsi CASE=... RES=$(RES) first)"
	$(if $(DONE_RUNS),$(MAKE) --no-print-directory $(addsuffix /metrics.yaml,$(DONE_RUNS)))

# The report of whatever metrics exist for RES; `sweep` makes them all first.
REPORT_RUNS = $(patsubst %/metrics.yaml,%,$(wildcard $(foreach c,$(CASES),$(call run_dir,$(c),$(RES))/metrics.yaml)))
report: metrics
	@$(MAKE) --no-print-directory $(REPORT_DIR)/report.md REPORT_INPUTS="$(REPORT_RUNS)"

$(REPORT_DIR)/report.md: $(addsuffix /metrics.yaml,$(REPORT_INPUTS)) tools/report/make_report.py
	@test -n "$(REPORT_INPUTS)" || { echo "report: no metrics.yaml for RES=$(RES)"; exit 2; }
	$(PY) tools/report/make_report.py $(REPORT_INPUTS) -o $(REPORT_DIR)

ifneq ($(SCHEDULER),slurm)
sweep: $(foreach c,$(CASES),$(call run_dir,$(c),$(RES))/metrics.yaml)
	@$(MAKE) --no-print-directory $(REPORT_DIR)/report.md \
	  REPORT_INPUTS="$(foreach c,$(CASES),$(call run_dir,$(c),$(RES)))"

# The outcome worth keeping, into the repository: metrics, the report, PNGs, provenance.
results:
	@$(PY) tools/sweep/collect_results.py --res $(RES) --runs out/runs --report $(REPORT_DIR) -o results/$(RES) $(CASES)

sweep-status:
	@$(PY) tools/sweep/sweep_status.py --runs out/runs --res $(RES) --jobs $(SWEEP_JOBS) $(CASES)
endif

# One small case end to end: valve at N=$(VALVE_N_demo), the demo FSI run, metrics, report.
pipeline-demo: $(call run_dir,$(DEMO_CASE),$(DEMO_RES))/metrics.yaml
	@$(MAKE) --no-print-directory $(DEMO_REPORT_DIR)/report.md RES=$(DEMO_RES) REPORT_DIR=$(DEMO_REPORT_DIR) \
	  REPORT_INPUTS="$(call run_dir,$(DEMO_CASE),$(DEMO_RES))"
	@echo "demo report: $(DEMO_REPORT_DIR)/report.md"

pipeline-help:
	@echo "cases: $(CASES)"
	@echo "make valves|metrics|report|sweep RES=demo|coarse|paper (now RES=$(RES)); make fsi CASE=<case> RES=..."
	@echo "make pipeline-demo: $(DEMO_CASE) at RES=$(DEMO_RES), report in $(DEMO_REPORT_DIR)"
	@echo "make sweep-status RES=...: one line per case and the time left (SWEEP_JOBS=$(SWEEP_JOBS) side by side)"
	@echo "target cases (make valves CASES=...): $(TARGET_CASES)"
	@echo "variables: VALVE_N_<res>, VESSEL_<res>, METRICS_CONFIG_<res>, FSI_THREADS=$(FSI_THREADS), FSIRUN_FLAGS, REPORT_DIR"
	@echo "on Slurm: make sweep|fsi|sweep-status ... SCHEDULER=slurm [DRY_RUN=1] (mk/slurm.mk, $(SLURM_CONFIG))"
