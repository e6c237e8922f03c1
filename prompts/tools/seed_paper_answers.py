#!/usr/bin/env python3
"""One-off provenance script: writes the answers App. G of the paper reports (GPT-4, temperature 0) into
prompts/recorded/gpt-4/<task>.json, one entry per task of tasks.yaml.

The answer text is copied from the paper's text exactly as printed (straight braces or curly quotes alike);
the prompt is psl_prompt.txt with the task description filled in, as methods/psl/plan_prompt.cc builds it.
The C++ store recomputes each entry's key from (model, temperature, system, prompt) when it loads.
Usage: prompts/tools/seed_paper_answers.py PATH/TO/paper_text.txt   (the paper as plain text)
"""
import json
import pathlib
import sys

import yaml

HERE = pathlib.Path(__file__).resolve().parent.parent
SYSTEM = "You are a helpful assistant."  # the system message of the official dev code (llm_utils.py)


def paper_answers(paper_text):
    """Maps an App. G task heading (e.g. 'RS-PickPlaceCan') to the 'Plan:' line that follows it."""
    lines = paper_text[paper_text.index("G LLM PROMPTS AND PLANS"):].splitlines()
    answers, heading = {}, None
    for line in lines:
        line = line.strip()
        if line.startswith("Plan:") and heading:
            answers[heading] = line[len("Plan:"):].strip()
            heading = None
        elif line and not line.startswith("Task Description") and " " not in line.rstrip(":"):
            heading = line.rstrip(":")
    return answers


def main():
    answers = paper_answers(pathlib.Path(sys.argv[1]).read_text(encoding="utf-8"))
    template = (HERE / "psl_prompt.txt").read_text(encoding="utf-8").strip()
    tasks = yaml.safe_load((HERE / "tasks.yaml").read_text(encoding="utf-8"))["tasks"]
    out_dir = HERE / "recorded" / "gpt-4"
    out_dir.mkdir(parents=True, exist_ok=True)
    for task in tasks:
        entry = {
            "model": "gpt-4",
            "temperature": 0.0,
            "system": SYSTEM,
            "prompt": template.replace("{description}", task["description"]),
            "response": answers[task["paper_name"]],
            "source": f"Dalal et al. (ICLR 2024), App. G, {task['paper_name']}",
        }
        path = out_dir / f"{task['name']}.json"
        path.write_text(json.dumps(entry, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        print(path.relative_to(HERE), entry["response"])


if __name__ == "__main__":
    main()
