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

data: $(VENV)/.installed
	$(MG) synth --out $(DATA)/train --hands shadowhand allegro barrett --objects procedural:1000,0 \
	  --families $(TRAIN_FAMILIES) --proposals-per-object 24 --max-stable-per-object 12 --workers 2 --objects-per-shard 4
	$(MG) synth --out $(DATA)/fewshot_robotiq3f --hands robotiq3f --objects procedural:100,1 \
	  --families $(TRAIN_FAMILIES) --proposals-per-object 30 --max-stable-per-object 10 --workers 2 --objects-per-shard 5
	$(MG) synth --out $(DATA)/unseen_real --hands shadowhand allegro barrett robotiq3f \
	  --objects ../shared/assets/objects/contactdb --proposals-per-object 12 --max-stable-per-object 8 --workers 2 --objects-per-shard 1
	$(MG) synth --out $(DATA)/unseen_proc --hands shadowhand allegro barrett robotiq3f --objects procedural:36,99 \
	  --families capsule tshape bottle box mug torus --proposals-per-object 12 --max-stable-per-object 8 --workers 2 --objects-per-shard 2

.PHONY: data
