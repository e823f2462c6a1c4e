# The two front-door commands (README): `make demo` and `make test`. Both create the virtualenv on first use,
# installing exactly the versions in requirements.lock.
VENV ?= .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
PORT ?= 8080

$(VENV)/.installed: pyproject.toml requirements.lock
	python3 -m venv $(VENV)
	$(PIP) install -q "$$(grep '^pip==' requirements.lock)"
	$(PIP) install -q -r requirements.lock
	$(PIP) install -q --no-deps --no-build-isolation -e .
	touch $@

install: $(VENV)/.installed

# Re-resolve every dependency on purpose (README: "Dependencies"), then run `make test`.
lock:
	tools/lock.sh

demo: $(VENV)/.installed
	$(VENV)/bin/machagrasp-viewer --hand robotiq3f --port $(PORT)

test: $(VENV)/.installed
	$(PY) -m pytest -q

lint: $(VENV)/.installed
	$(VENV)/bin/ruff check . && $(VENV)/bin/ruff format --check . && $(VENV)/bin/mypy

.PHONY: install lock demo test lint

# --- Reproducing the shipped data sets, checkpoints, reports and model card (hours on 2 CPU cores) ----------
# `make data`, then `make train`, then `make eval`, then `make card`. Every step resumes: re-run it after an
# interruption and finished work is kept (synthesis shards, training epochs, finished runs).
TRAIN_HANDS := shadowhand allegro barrett
TRAIN_FAMILIES := box cylinder sphere ellipsoid superquadric convex_hull torus mug lshape
MG := $(VENV)/bin/machagrasp
DATA := static_assets/data
CKPT := static_assets/checkpoints
EVAL := $(CKPT)/eval
RUNS := runs

# The sets: strict labels, best of 4 pre-shapes per proposal, proposals tilted up to 20 deg, a recorded perturbed
# replay (MODEL_CARD.md, "Data").
SETS := --preshapes 4 --tilt-deg 20 --replays --workers 2
# The two unseen test sets also keep, of each proposal's strict-stable candidates, one that passes the anchors'
# hold tests where one exists (the training sets are made without).
TESTSETS := $(SETS) --anchor-checks paper dro
data: $(VENV)/.installed
	$(MG) synth --out $(DATA)/unseen_real --hands shadowhand allegro barrett robotiq3f \
	  --objects ../shared/assets/objects/contactdb --proposals-per-object 12 --max-stable-per-object 8 --objects-per-shard 1 $(TESTSETS)
	$(MG) synth --out $(DATA)/unseen_proc --hands shadowhand allegro barrett robotiq3f --objects procedural:36,99 \
	  --families capsule tshape bottle box mug torus --proposals-per-object 12 --max-stable-per-object 8 --objects-per-shard 2 $(TESTSETS)
	$(MG) synth --out $(DATA)/fewshot_robotiq3f --hands robotiq3f --objects procedural:100,1 \
	  --families $(TRAIN_FAMILIES) --proposals-per-object 14 --max-stable-per-object 10 --objects-per-shard 5 $(SETS)
	$(MG) synth --out $(DATA)/train --hands shadowhand allegro barrett --objects procedural:1050,0 \
	  --families $(TRAIN_FAMILIES) --proposals-per-object 24 --max-stable-per-object 20 --objects-per-shard 5 $(SETS)

# The checkpoints: KAL and MSE over three seeds on the train set (seed 0 ships), each calibrated; the shipped pair
# fine-tuned on robotiq3f and calibrated; the multi-hand KAL (the three hands + procedural hands) for zero-shot
# use, and the same without allegro for the held-out-twin report. A run is done when its summary.json exists
# (an interrupted one resumes from its last epoch). `make -j2 train` runs two trainings at once.
SEEDS := 0 1 2
TRAIN_ARGS := --preset cpu --epochs 30 --local-points 128 --threads 1
CALIBRATE := --max-grasps-per-hand 300 --margins 0 0.05
RUNS_V2 := $(foreach s,$(SEEDS),$(RUNS)/v2/kal_s$(s)/CALIBRATED $(RUNS)/v2/mse_s$(s)/CALIBRATED)
train: $(RUNS_V2) $(CKPT)/robotiq3f_kal.safetensors $(CKPT)/robotiq3f_mse.safetensors $(CKPT)/multihand_kal.safetensors \
	  $(RUNS)/mh/kal_noallegro/CALIBRATED $(CKPT)/multihand_kal_canonical.safetensors
	cp $(RUNS)/v2/kal_s0/best.safetensors $(CKPT)/kal.safetensors
	cp $(RUNS)/v2/mse_s0/best.safetensors $(CKPT)/mse.safetensors

loss = $(firstword $(subst _s, ,$(1)))
seed = $(lastword $(subst _s, ,$(1)))
$(RUNS)/v2/%/summary.json: | $(VENV)/.installed
	$(MG) train --data $(DATA)/train --loss $(call loss,$*) --seed $(call seed,$*) $(TRAIN_ARGS) --out $(RUNS)/v2/$* \
	  --name $(shell echo $(call loss,$*) | tr a-z A-Z)
$(RUNS)/v2/%/CALIBRATED: $(RUNS)/v2/%/summary.json
	$(MG) calibrate --checkpoint $(RUNS)/v2/$*/best.safetensors --data $(DATA)/train $(CALIBRATE)
	touch $@

# The shipped few-shot pair: the seed-0 runs fine-tuned on the robotiq3f set.
$(CKPT)/robotiq3f_%.safetensors: $(RUNS)/v2/%_s0/CALIBRATED
	$(MG) finetune --checkpoint $(RUNS)/v2/$*_s0/best.safetensors --hand robotiq3f --data $(DATA)/fewshot_robotiq3f \
	  --out $(RUNS)/v2/ft_$* --threads 1 --name "$(shell echo $* | tr a-z A-Z) few-shot robotiq3f"
	cp $(RUNS)/v2/ft_$*/best.safetensors $@
	$(MG) calibrate --checkpoint $@ --data $(DATA)/fewshot_robotiq3f --max-grasps-per-hand 100 --margins 0 0.05

# Multi-hand: 60 procedural hands (no jaws), a small synthesis on them, and KAL on them with the three hands
# (only hands with at least 20 stable grasps: fewer may leave none in the 8:1:1 object split).
MH := $(RUNS)/mh
MH_HANDS = shadowhand allegro barrett $$($(MG) stats $(MH)/data | awk '/stable \// && $$2 >= 20 {print $$1}')
MH_TRAIN := --loss kal --preset cpu --epochs 20 --local-points 128 --seed 0 --threads 2
$(MH)/data/DONE: | $(VENV)/.installed
	$(MG) hand generate $(MH)/hands 60 --seed 7 > /dev/null
	$(MG) synth --out $(MH)/data --hands $(MH)/hands/*.urdf --objects procedural:30,5 --proposals-per-object 6 \
	  --max-stable-per-object 3 --objects-per-shard 2 --preshapes 1 --workers 2
	touch $@
$(CKPT)/multihand_kal.safetensors: $(MH)/data/DONE
	$(MG) train --data $(DATA)/train $(MH)/data --hands $(MH_HANDS) $(MH_TRAIN) --out $(MH)/kal --name "KAL multi-hand"
	$(MG) calibrate --checkpoint $(MH)/kal/best.safetensors --data $(DATA)/train --max-grasps-per-hand 150 --margins 0 --threads 2
	cp $(MH)/kal/best.safetensors $@
$(MH)/kal_noallegro/CALIBRATED: $(MH)/data/DONE
	$(MG) train --data $(DATA)/train $(MH)/data --hands $(filter-out allegro,$(MH_HANDS)) $(MH_TRAIN) \
	  --out $(MH)/kal_noallegro --name "KAL multi-hand, no allegro"
	$(MG) calibrate --checkpoint $(MH)/kal_noallegro/best.safetensors --data $(DATA)/train --hands shadowhand barrett \
	  --max-grasps-per-hand 150 --margins 0 --threads 2
	touch $@

# The same recipe with canonical joint signs (the articulation does not depend on how a URDF writes a joint).
$(MH)/kal_canonical/CALIBRATED: $(MH)/data/DONE
	$(MG) train --data $(DATA)/train $(MH)/data --hands $(MH_HANDS) $(MH_TRAIN) --canonical-signs \
	  --out $(MH)/kal_canonical --name "KAL multi-hand, canonical signs"
	$(MG) calibrate --checkpoint $(MH)/kal_canonical/best.safetensors --data $(DATA)/train --max-grasps-per-hand 150 \
	  --margins 0 --threads 2
	touch $@
$(CKPT)/multihand_kal_canonical.safetensors: $(MH)/kal_canonical/CALIBRATED
	cp $(MH)/kal_canonical/best.safetensors $@
# ... and its twin trained as written, for the comparison (not shipped).
$(MH)/kal_written/CALIBRATED: $(MH)/data/DONE
	$(MG) train --data $(DATA)/train $(MH)/data --hands $(MH_HANDS) $(MH_TRAIN) --out $(MH)/kal_written \
	  --name "KAL multi-hand"
	$(MG) calibrate --checkpoint $(MH)/kal_written/best.safetensors --data $(DATA)/train --max-grasps-per-hand 150 \
	  --margins 0 --threads 2
	touch $@

# Leave one out: the canonical multi-hand recipe without each real hand's bundled twin (the real hands are in no
# training set), absent from the data, the eigengrasps and the decode calibration; each zero-shot on the real
# hand and its twin, beside the checkpoint trained on everything, the constant start and the oracle.
LOO_HANDS := allegro barrett shadowhand
# ... and the real hands no training set has a twin of: for them the checkpoint trained on everything is the
# one left without them.
LOO_UNSEEN := shared:robotiq_3finger more:schunk_svh_hand more:panda_gripper
$(MH)/loo_%/CALIBRATED: $(MH)/data/DONE
	$(MG) train --data $(DATA)/train $(MH)/data --hands $(filter-out $*,$(MH_HANDS)) $(MH_TRAIN) --canonical-signs \
	  --out $(MH)/loo_$* --name "KAL multi-hand canonical, without $*"
	$(MG) calibrate --checkpoint $(MH)/loo_$*/best.safetensors --data $(DATA)/train \
	  --hands $(filter-out $*,shadowhand allegro barrett) --max-grasps-per-hand 150 --margins 0 --threads 2
	touch $@
loo: $(foreach h,$(LOO_HANDS),$(MH)/loo_$(h)/CALIBRATED)
	$(foreach h,$(LOO_HANDS),$(MG) evaluate --checkpoint $(MH)/loo_$(h)/best.safetensors \
	  --compare $(CKPT)/multihand_kal_canonical.safetensors --hands shared:$(h) $(h) $(ZS) --baselines oracle mid \
	  $(EV) $(call report,loo_$(h)) &&) true
	$(MG) evaluate --checkpoint $(CKPT)/multihand_kal_canonical.safetensors --hands $(LOO_UNSEEN) $(ZS) \
	  --baselines oracle mid $(EV) $(call report,loo_unseen)

# Any hand: 540 procedural hands (jaws included; each movable joint written with the opposite sign convention
# with chance 0.3), up to 3 stable grasps from the best of 2 pre-shapes on each of 48 training-family objects
# (at most 144 per hand), into static_assets/data/anyhand in 24 shards, the hands' URDFs beside them in its
# hands/ (made again from their seed each time: the same files). The synthesis resumes: rerun to continue it,
# over several sittings.
AH_HANDS := $(DATA)/anyhand/hands
anyhand-data: | $(VENV)/.installed
	$(MG) hand generate $(AH_HANDS) 540 --seed 9 --jaws --reverse-share 0.3 > /dev/null
	$(MG) synth --out $(DATA)/anyhand --hands $(AH_HANDS)/*.urdf --objects procedural:48,6 --families $(TRAIN_FAMILIES) \
	  --proposals-per-object 8 --max-stable-per-object 3 --objects-per-shard 2 --preshapes 2 --workers 2
# ... and the canonical multi-hand recipe on it with the three hands (every any-hand hand with at least 20 stable
# grasps), calibrated on the three hands: the zero-shot default (predict.ZERO_SHOT).
AH_PROC_NAMES = $$($(MG) stats $(DATA)/anyhand | awk '/stable \// && $$2 >= 20 {print $$1}')
AH_HAND_NAMES = $(TRAIN_HANDS) $(AH_PROC_NAMES)
$(RUNS)/anyhand/kal_canonical/CALIBRATED: | anyhand-data
	$(MG) train --data $(DATA)/train $(DATA)/anyhand --hands $(AH_HAND_NAMES) $(MH_TRAIN) --canonical-signs \
	  --out $(RUNS)/anyhand/kal_canonical --name "KAL any-hand, canonical signs"
	$(MG) calibrate --checkpoint $(RUNS)/anyhand/kal_canonical/best.safetensors --data $(DATA)/train \
	  --max-grasps-per-hand 150 --margins 0 --threads 2
	touch $@
$(CKPT)/anyhand_kal_canonical.safetensors: $(RUNS)/anyhand/kal_canonical/CALIBRATED
	cp $(RUNS)/anyhand/kal_canonical/best.safetensors $@
anyhand-train: $(CKPT)/anyhand_kal_canonical.safetensors
# ... zero-shot on hands no training set holds: the real hands (allegro, barrett and shadowhand have bundled
# twins in the train set; the Robotiq, the Schunk hand and the Panda have none), 12 fresh procedural hands as
# written and reversed, and the 9 jaws of seed 11; beside the shipped canonical checkpoint, the constant start
# and the oracle.
AH := $(RUNS)/anyhand
AH_CKPT := $(AH)/kal_canonical/best.safetensors
$(AH)/FRESH: | $(VENV)/.installed
	$(MG) hand generate $(AH)/fresh 12 --seed 8 > /dev/null
	$(MG) hand generate $(AH)/fresh_rev 12 --seed 8 --reverse-share 0.5 > /dev/null
	for f in $(AH)/fresh_rev/proc_*.urdf; do sed 's/<robot name="proc_/<robot name="rev_proc_/' $$f \
	  > $(AH)/fresh_rev/rev_$$(basename $$f) && rm $$f; done
	$(MG) hand generate $(AH)/jaw_all 80 --seed 11 --jaws > /dev/null
	mkdir -p $(AH)/jaws && cp $(AH)/jaw_all/proc_jaw_*.urdf $(AH)/jaws/
	touch $@
anyhand-eval: $(AH)/kal_canonical/CALIBRATED $(AH)/FRESH
	$(MG) evaluate --checkpoint $(AH_CKPT) --compare $(CKPT)/multihand_kal_canonical.safetensors \
	  --hands shared more $(AH)/fresh/*.urdf $(AH)/fresh_rev/*.urdf $(AH)/jaws/*.urdf $(ZS) --baselines oracle mid \
	  $(EV) $(call report,zeroshot_anyhand)
# ... and through the selection: a success score for it on the scored decodes (the three training hands'
# candidates), then the selection metric zero-shot on the real hands (40 unseen objects each) and the jaws
# (10 each), every ranker and generator on the same verdicts.
AH_SELECT := --proposals 32 --prior 8 --reproduction 0 --workers 2
$(AH)/score/scored.safetensors: $(AH)/kal_canonical/CALIBRATED
	$(MG) train-score --checkpoint $(AH_CKPT) --data $(DATA)/scored_train --out $(AH)/score $(SCORE_ARGS)
anyhand-select: $(AH)/score/scored.safetensors $(AH)/FRESH
	$(MG) evaluate-selection --checkpoint $(AH)/score/scored.safetensors --hands shared:robotiq_3finger \
	  more:schunk_svh_hand more:panda_gripper shared:allegro shared:barrett shared:shadowhand --max-objects 40 \
	  $(AH_SELECT) --out $(EVAL)/selection_zeroshot.json --report $(EVAL)/selection_zeroshot.md \
	  --candidates $(EVAL)/selection_zeroshot_candidates.npz
	$(MG) evaluate-selection --checkpoint $(AH)/score/scored.safetensors --hands $(AH)/jaws/*.urdf --max-objects 10 \
	  $(AH_SELECT) --out $(EVAL)/selection_zeroshot_jaws.json --report $(EVAL)/selection_zeroshot_jaws.md \
	  --candidates $(EVAL)/selection_zeroshot_jaws_candidates.npz

# Leave one out through the selection: the any-hand recipe again without each twinned real hand's bundled twin
# (absent from the data, the eigengrasps and the decode calibration; the real hands are in no training set),
# then the selection metric zero-shot on the real hand (40 unseen objects, the same proposals as
# anyhand-select). On a hand a checkpoint was not trained on the product ranks by ε, so no success score is
# trained and none of the score's data can hold the hand.
$(AH)/loo_%/CALIBRATED: | $(VENV)/.installed
	$(MG) train --data $(DATA)/train $(DATA)/anyhand --hands $(filter-out $*,$(TRAIN_HANDS)) $(AH_PROC_NAMES) \
	  $(MH_TRAIN) --canonical-signs --out $(AH)/loo_$* --name "KAL any-hand canonical, without $*"
	$(MG) calibrate --checkpoint $(AH)/loo_$*/best.safetensors --data $(DATA)/train \
	  --hands $(filter-out $*,$(TRAIN_HANDS)) --max-grasps-per-hand 150 --margins 0 --threads 2
	touch $@
$(EVAL)/selection_loo_%.json: $(AH)/loo_%/CALIBRATED
	$(MG) evaluate-selection --checkpoint $(AH)/loo_$*/best.safetensors --hands shared:$* --max-objects 40 \
	  $(AH_SELECT) --out $@ --report $(EVAL)/selection_loo_$*.md --candidates $(EVAL)/selection_loo_$*_candidates.npz
# ... and by proposal success, as `make loo` (the network alone, + decode, beside the shipped any-hand checkpoint)
$(EVAL)/loo_anyhand_%.json: $(AH)/loo_%/CALIBRATED
	$(MG) evaluate --checkpoint $(AH)/loo_$*/best.safetensors --compare $(CKPT)/anyhand_kal_canonical.safetensors \
	  --hands shared:$* $* $(ZS) --baselines oracle mid $(EV) $(call report,loo_anyhand_$*)
loo-select: $(foreach h,$(LOO_HANDS),$(EVAL)/selection_loo_$(h).json $(EVAL)/loo_anyhand_$(h).json)

# Parallel jaws in synthesis: the 9 jaws among 80 procedural hands of seed 11 and the Panda gripper, on 24
# training-family objects (seed 6), at the any-hand settings (8 proposals, best of 2 pre-shapes) and at the
# train set's generator (16 proposals, best of 4); `stats` counts the objects with a stable grasp per hand.
JAWS := $(RUNS)/jaws
JAW_SYNTH = $(MG) synth --hands $(JAWS)/hands/*.urdf ../shared/assets/more_hands/panda_gripper/panda_gripper.urdf \
	  --objects procedural:24,6 --families $(TRAIN_FAMILIES) --max-stable-per-object 3 --objects-per-shard 4 --workers 2
jaws: | $(VENV)/.installed
	$(MG) hand generate $(JAWS)/all 80 --seed 11 --jaws > /dev/null
	mkdir -p $(JAWS)/hands && cp $(JAWS)/all/proc_jaw_*.urdf $(JAWS)/hands/
	$(JAW_SYNTH) --out $(JAWS)/p8x2 --proposals-per-object 8 --preshapes 2
	$(JAW_SYNTH) --out $(JAWS)/p16x4 --proposals-per-object 16 --preshapes 4
	$(MG) stats $(JAWS)/p8x2 && $(MG) stats $(JAWS)/p16x4

# Generate and select: KAL and MSE with 8 hypotheses, the scored decodes on KAL's training objects, a success
# score on each, the pair fine-tuned on robotiq3f with its own score, and the selection reports
# (static_assets/checkpoints/*_select.safetensors and eval/selection*.*).
K8 := $(RUNS)/k8
SCORE_ARGS := --no-use-object --dropout 0.3 --weight-decay 0.001
SELECT := --max-objects 40 --proposals 32 --prior 8 --reproduction 150 --workers 2
select: $(foreach m,kal_select mse_select robotiq3f_kal_select robotiq3f_mse_select,$(CKPT)/$(m).safetensors)
	$(MG) evaluate-selection --checkpoint $(CKPT)/kal_select.safetensors $(SELECT) \
	  --out $(EVAL)/selection.json --candidates $(EVAL)/selection_candidates.npz --report $(EVAL)/selection.md \
	  --plot $(EVAL)/selection_reliability.png
	$(MG) evaluate-selection --checkpoint $(CKPT)/robotiq3f_kal_select.safetensors --hands robotiq3f $(SELECT) \
	  --out $(EVAL)/selection_robotiq3f.json --candidates $(EVAL)/selection_robotiq3f_candidates.npz \
	  --report $(EVAL)/selection_robotiq3f.md --plot $(EVAL)/selection_robotiq3f_reliability.png
LOSS_NAME = $(shell echo $(1) | tr a-z A-Z)
$(K8)/%_s0/CALIBRATED: | $(VENV)/.installed
	$(MG) train --data $(DATA)/train --loss $* $(TRAIN_ARGS) --seed 0 --hypotheses 8 --out $(K8)/$*_s0 \
	  --name $(call LOSS_NAME,$*)-K8
	$(MG) calibrate --checkpoint $(K8)/$*_s0/best.safetensors --data $(DATA)/train $(CALIBRATE)
	touch $@
$(K8)/SCORED: $(K8)/kal_s0/CALIBRATED
	$(MG) synth-scored --out $(DATA)/scored_train --checkpoint $(K8)/kal_s0/best.safetensors --n-objects 150 \
	  --proposals-per-object 8 --prior 8 --objects-per-shard 3 --workers 2
	touch $@
$(CKPT)/%_select.safetensors: $(K8)/%_s0/CALIBRATED $(K8)/SCORED
	$(MG) train-score --checkpoint $(K8)/$*_s0/best.safetensors --data $(DATA)/scored_train --out $(K8)/score_$* \
	  $(SCORE_ARGS)
	cp $(K8)/score_$*/scored.safetensors $@
# The few-shot pair: each K8 run fine-tuned on the robotiq3f set and calibrated there; its score is trained on
# the same scored decodes (the training hands' candidates).
$(CKPT)/robotiq3f_%_select.safetensors: $(K8)/%_s0/CALIBRATED $(K8)/SCORED
	$(MG) finetune --checkpoint $(K8)/$*_s0/best.safetensors --hand robotiq3f --data $(DATA)/fewshot_robotiq3f \
	  --out $(K8)/ft_$* --threads 1 --name "$(call LOSS_NAME,$*)-K8 few-shot robotiq3f"
	$(MG) calibrate --checkpoint $(K8)/ft_$*/best.safetensors --data $(DATA)/fewshot_robotiq3f \
	  --max-grasps-per-hand 100 --margins 0 0.05
	$(MG) train-score --checkpoint $(K8)/ft_$*/best.safetensors --data $(DATA)/scored_train --out $(K8)/ft_$*_score \
	  $(SCORE_ARGS)
	cp $(K8)/ft_$*_score/scored.safetensors $@

# The rankers judged under paper and dro beside strict, on 10 of the stored selection's 40 objects per hand
# (every candidate of those hold-tested under both: 36,480 hold tests).
select-beside: | $(VENV)/.installed
	$(MG) evaluate-selection --checkpoint $(CKPT)/kal_select.safetensors --from-candidates $(EVAL)/selection_candidates.npz \
	  --max-objects 40 --beside paper dro --reproduction 0 --workers 2 --out $(EVAL)/selection_beside.json \
	  --report $(EVAL)/selection_beside.md --candidates $(EVAL)/selection_beside_candidates.npz

# The reports in static_assets/checkpoints/eval (JSON, Markdown and plot), from the shipped checkpoints.
EV := --workers 2 --no-progress
BASE := --checkpoint $(CKPT)/kal.safetensors --compare $(CKPT)/mse.safetensors --hands shadowhand allegro barrett
UNSEEN := --data $(DATA)/unseen_real $(DATA)/unseen_proc
report = --out $(EVAL)/$(1).json --report $(EVAL)/$(1).md
ZS := --data $(DATA)/unseen_real --train-data $(DATA)/train --proposals-per-object 20 --max-objects 4 --max-grasps-per-hand 0
eval: $(VENV)/.installed $(MH)/kal_written/CALIBRATED
	$(MG) evaluate $(BASE) $(UNSEEN) --train-data $(DATA)/train --proposals-per-object 0 --max-grasps-per-hand 150 \
	  --margin-sweep 0 --protocol all $(EV) $(call report,base_reproduction) --plot $(EVAL)/base_reproduction.png
	$(MG) evaluate --checkpoint $(CKPT)/robotiq3f_kal.safetensors --compare $(CKPT)/robotiq3f_mse.safetensors \
	  $(CKPT)/kal.safetensors --hands robotiq3f $(UNSEEN) --train-data $(DATA)/fewshot_robotiq3f --train-split all \
	  --proposals-per-object 0 --max-grasps-per-hand 300 --margin-sweep 0 --protocol all $(EV) $(call report,fewshot) \
	  --plot $(EVAL)/fewshot.png
	$(MG) evaluate $(BASE) $(UNSEEN) --train-data $(DATA)/train --proposals-per-object 20 --max-objects 20 \
	  --max-grasps-per-hand 0 --protocol all $(EV) $(call report,base_proposals) --plot $(EVAL)/base_proposals.png
	$(MG) evaluate --checkpoint $(CKPT)/kal.safetensors --compare $(CKPT)/mse.safetensors --hands shared \
	  --data $(DATA)/unseen_real --train-data $(DATA)/train --proposals-per-object 20 --max-objects 4 \
	  --max-grasps-per-hand 0 --baselines oracle mid $(EV) $(call report,zeroshot) --plot $(EVAL)/zeroshot.png
	$(MG) evaluate $(BASE) $(foreach s,1 2,$(RUNS)/v2/kal_s$(s)/best.safetensors $(RUNS)/v2/mse_s$(s)/best.safetensors) \
	  $(UNSEEN) --train-data $(DATA)/train --max-grasps-per-hand 100 --proposals-per-object 10 --max-objects 10 \
	  --baselines $(EV) $(call report,seeds)
	$(MG) evaluate --checkpoint $(CKPT)/multihand_kal.safetensors --compare $(CKPT)/kal.safetensors --hands shared \
	  --data $(DATA)/unseen_real --train-data $(DATA)/train --proposals-per-object 20 --max-objects 4 \
	  --max-grasps-per-hand 0 --baselines oracle mid $(EV) $(call report,zeroshot_multihand)
	$(MG) hand generate $(MH)/fresh 12 --seed 8 > /dev/null
	$(MG) evaluate --checkpoint $(MH)/kal_noallegro/best.safetensors --compare $(CKPT)/multihand_kal.safetensors \
	  --hands allegro shared:allegro $(MH)/fresh/*.urdf --data $(DATA)/unseen_real --train-data $(DATA)/train \
	  --proposals-per-object 20 --max-objects 4 --max-grasps-per-hand 0 --baselines oracle mid $(EV) \
	  $(call report,zeroshot_heldout)
	$(MG) hand generate $(MH)/fresh_rev 12 --seed 8 --reverse-share 0.5 > /dev/null
	for f in $(MH)/fresh_rev/proc_*.urdf; do sed 's/<robot name="proc_/<robot name="rev_proc_/' $$f \
	  > $(MH)/fresh_rev/rev_$$(basename $$f) && rm $$f; done
	$(MG) evaluate --checkpoint $(CKPT)/multihand_kal_canonical.safetensors --compare $(MH)/kal_written/best.safetensors \
	  --hands shared $(MH)/fresh/*.urdf $(MH)/fresh_rev/*.urdf $(ZS) --baselines oracle mid $(EV) \
	  $(call report,zeroshot_canonical)
	$(MG) evaluate --checkpoint $(CKPT)/multihand_kal.safetensors --hands shared $(MH)/fresh/*.urdf \
	  $(MH)/fresh_rev/*.urdf $(ZS) --baselines $(EV) $(call report,zeroshot_multihand_reversed)

# `machagrasp adapt` at its default sizes from kal: on hands the base has not seen (the bundled and the real
# Robotiq) and on one it was trained on (allegro); each run's summary in $(EVAL)/adapt/<hand>.json.
SHARED ?= ../shared/assets
ADAPT_HANDS := robotiq3f allegro $(SHARED)/hands/robotiq_3finger/robotiq_3finger.urdf
adapt-eval: $(VENV)/.installed
	$(foreach h,$(ADAPT_HANDS),$(MG) adapt --hand $(h) --out $(RUNS)/adapt/$(basename $(notdir $(h))) --json \
	  --no-progress > $(EVAL)/adapt/$(basename $(notdir $(h))).json &&) true

# The model card's and README's tables, from the reports (`machagrasp card --check` only compares).
card: $(VENV)/.installed
	$(MG) card

.PHONY: data train eval card select adapt-eval anyhand-data anyhand-train anyhand-eval anyhand-select select-beside loo loo-select jaws
.SECONDARY:  # keep every run's files: they are what a rerun resumes from
