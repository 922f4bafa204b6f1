# The pipeline on a Slurm cluster (issue 24). Included by the top-level Makefile with
# mk/pipeline.mk, whose file targets the jobs run (one target per job):
#
#   make sweep RES=... SCHEDULER=slurm        submits vessel -> valve -> FSI -> metrics per case
#                                             and one report job after all metrics jobs; prints
#                                             the job ids (DRY_RUN=1: prints the job scripts)
#   make fsi CASE=... RES=... SCHEDULER=slurm the vessel, valve and FSI jobs of one case
#   make sweep-status RES=... SCHEDULER=slurm one line per case: queued / running leg k at
#                                             t = ... / done / failed (why)
#
# The FSI job is requeued at its time limit and continues from its checkpoint
# (tools/sweep/slurm_leg.sh); settings in $(SLURM_CONFIG) (params/cluster/slurm.yaml), or
# SLURM_PARTITION, SLURM_ACCOUNT, SLURM_QOS, SLURM_MEM (every job), SLURM_TIME, SLURM_CPUS
# (the FSI jobs; its cores are fsirun's threads), SLURM_SIGNAL_MARGIN_S, SLURM_SET="key=value
# ..." (tools/sweep/slurm_submit.py --set). The variables given on the make command line
# (FSIRUN=..., VALVE_N_coarse=..., ...) are passed on to every job's make.

SCHEDULER ?= local
ifneq ($(filter-out local slurm,$(SCHEDULER))$(word 2,$(SCHEDULER)),)
$(error SCHEDULER=$(SCHEDULER): expected local or slurm)
endif

SLURM_CONFIG ?= params/cluster/slurm.yaml
SLURM_DIR ?= out/slurm/$(RES)
SLURM_SET ?=
DRY_RUN ?=

# Command-line variables passed on to the jobs (RES is passed always; not the scheduler's own,
# nor FSI_THREADS: the FSI job's threads are its cores).
slurm_quote = '$(subst ','\'',$(1))'
SLURM_NOT_PASSED := SCHEDULER DRY_RUN CASE RES FSI_THREADS SLURM_% MAKEFLAGS MAKEOVERRIDES
SLURM_MAKE_VARS = $(foreach v,$(filter-out $(SLURM_NOT_PASSED),$(.VARIABLES)),$(if $(filter command line,$(origin $(v))),--make-var $(call slurm_quote,$(v)=$($(v)))))
SLURM_SETS = $(if $(SLURM_PARTITION),--set $(call slurm_quote,partition=$(SLURM_PARTITION))) \
             $(if $(SLURM_ACCOUNT),--set $(call slurm_quote,account=$(SLURM_ACCOUNT))) \
             $(if $(SLURM_QOS),--set $(call slurm_quote,qos=$(SLURM_QOS))) \
             $(if $(SLURM_MEM),--set $(call slurm_quote,mem=$(SLURM_MEM))) \
             $(if $(SLURM_TIME),--set $(call slurm_quote,fsi.time=$(SLURM_TIME))) \
             $(if $(SLURM_CPUS),--set $(call slurm_quote,fsi.cpus=$(SLURM_CPUS))) \
             $(if $(SLURM_SIGNAL_MARGIN_S),--set $(call slurm_quote,signal_margin_s=$(SLURM_SIGNAL_MARGIN_S))) \
             $(foreach s,$(SLURM_SET),--set $(call slurm_quote,$(s)))
slurm_case_args = --case $(1) $(call valve_dir,$(1),$(RES))/valve.yaml $(call run_dir,$(1),$(RES))/fsirun.done \
                  $(call run_dir,$(1),$(RES))/metrics.yaml
SLURM_SUBMIT = $(PY) tools/sweep/slurm_submit.py --config $(SLURM_CONFIG) --res $(RES) --root $(CURDIR) \
  --make $(MAKE) --slurm-dir $(SLURM_DIR) --vessel out/vessels/$(VESSEL_$(RES))/vessel.yaml \
  --make-var RES=$(RES) $(SLURM_MAKE_VARS) $(SLURM_SETS) $(if $(DRY_RUN),--dry-run) \
  $(foreach e,$(VALVEGEN) $(AORTAGEN) $(FSIRUN) $(VALVEMETRICS),--require $(e))

ifeq ($(SCHEDULER),slurm)
sweep:
	@$(SLURM_SUBMIT) $(foreach c,$(CASES),$(call slurm_case_args,$(c))) \
	  --report --report-var $(call slurm_quote,CASES=$(CASES)) --report-var REPORT_DIR=$(REPORT_DIR)

fsi:
	@test -n "$(CASE)" || { echo "make fsi: set CASE=<one of: $(CASES)> and RES=demo|coarse|paper"; exit 2; }
	@$(SLURM_SUBMIT) --no-metrics $(call slurm_case_args,$(CASE))

sweep-status:
	@$(PY) tools/sweep/slurm_status.py --runs out/runs --res $(RES) --slurm-dir $(SLURM_DIR) $(CASES)
endif
