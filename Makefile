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

# --- Reproducing the shipped data sets, checkpoints and model card (hours on 2 CPU cores) ------------------
TRAIN_FAMILIES := box cylinder sphere ellipsoid superquadric convex_hull torus mug lshape
MG := $(VENV)/bin/machagrasp
DATA := static_assets/data
CKPT := static_assets/checkpoints

# The v2 sets: strict 2 labels, best of 4 pre-shapes per proposal, proposals tilted up to 20 deg, a recorded
# perturbed replay (MODEL_CARD.md, "Data"). Resumable: re-run after an interruption.
V2 := --preshapes 4 --tilt-deg 20 --replays --workers 2
# The two unseen test sets also keep, of each proposal's strict-stable candidates, one that passes the anchors'
# hold tests where one exists (issue 10; the training sets predate it).
TESTSETS := $(V2) --anchor-checks paper dro
data: $(VENV)/.installed
	$(MG) synth --out $(DATA)/unseen_real --hands shadowhand allegro barrett robotiq3f \
	  --objects ../shared/assets/objects/contactdb --proposals-per-object 12 --max-stable-per-object 8 --objects-per-shard 1 $(TESTSETS)
	$(MG) synth --out $(DATA)/unseen_proc --hands shadowhand allegro barrett robotiq3f --objects procedural:36,99 \
	  --families capsule tshape bottle box mug torus --proposals-per-object 12 --max-stable-per-object 8 --objects-per-shard 2 $(TESTSETS)
	$(MG) synth --out $(DATA)/fewshot_robotiq3f --hands robotiq3f --objects procedural:100,1 \
	  --families $(TRAIN_FAMILIES) --proposals-per-object 14 --max-stable-per-object 10 --objects-per-shard 5 $(V2)
	$(MG) synth --out $(DATA)/train --hands shadowhand allegro barrett --objects procedural:1050,0 \
	  --families $(TRAIN_FAMILIES) --proposals-per-object 24 --max-stable-per-object 20 --objects-per-shard 5 $(V2)

.PHONY: data
