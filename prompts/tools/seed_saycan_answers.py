#!/usr/bin/env python3
"""One-off provenance script: writes SayCan answers (GPT-4, temperature 0) for every robosuite and Meta-World
task of tasks.yaml into prompts/recorded/gpt-4/saycan/<task>.json.

The paper prints no SayCan answers (App. E.4 gives only the prompt and the skill libraries), so the answers
below are authored by the harness: the plan a correct reply gives, written with the library's own skill
names (including the paper's "bread slide" (sic)), in the order of the task description. Each entry's
"source" says so. The prompt is saycan_prompt.txt with {skills} (the suite's library joined by ", ") and
{description} filled in, as methods/llm/prompt_library.cc (PromptLibrary::SayCanPrompt) builds it; the C++
store recomputes each entry's key from (model, temperature, system, prompt) when it loads.
Usage: prompts/tools/seed_saycan_answers.py
"""
import json
import pathlib

import yaml

HERE = pathlib.Path(__file__).resolve().parent.parent
SYSTEM = "You are a helpful assistant."  # the system message of the official dev code (llm_utils.py)
SOURCE = ("authored by psl-harness (prompts/tools/seed_saycan_answers.py): the paper reports no SayCan "
          "answers; this is the plan a correct GPT-4 reply gives with the App. E.4 skill library")

# Task -> the answer's skills, one per line of a numbered list.
ANSWERS = {
    "RS-Can": ["pick can", "put can on/in bin 1"],
    "RS-Cereal": ["pick cereal", "put cereal on/in bin 3"],
    "RS-Milk": ["pick milk", "put milk on/in bin 2"],
    "RS-Bread": ["pick bread slice", "put bread slide on/in bin 4"],
    "RS-CanBread": ["pick can", "put can on/in bin 1", "pick bread slice", "put bread slide on/in bin 4"],
    "RS-CerealMilk": ["pick milk", "put milk on/in bin 2", "pick cereal", "put cereal on/in bin 3"],
    "RS-NutAssembly": ["pick silver nut", "put silver nut on/in silver peg", "pick gold nut",
                       "put gold nut on/in gold peg"],
    "RS-NutSquare": ["pick gold nut", "put gold nut on/in gold peg"],
    "RS-NutRound": ["pick silver nut", "put silver nut on/in silver peg"],
    "RS-Lift": ["pick cube"],
    "RS-Door": ["grasp door handle", "turn door handle"],
    # Meta-World (App. E.4's library: grasp cube, place cube on/in X, grasp hammer, place hammer, hit nail with
    # hammer, grasp wrench, lift wrench).
    "MW-BinPick": ["grasp cube", "place cube on/in blue bin"],
    "MW-Hammer": ["grasp hammer", "hit nail with hammer"],
    "MW-Disassemble": ["grasp wrench", "lift wrench"],
    # The library has no skill that places the wrench: a reply restricted to it uses its only place skill.
    "MW-Assembly": ["grasp wrench", "place cube on/in maroon peg"],
}
NOTES = {
    "MW-Assembly": "; the Meta-World library has no skill that places the wrench, so the answer uses its only "
                   "place skill (place cube on/in X) with the peg",
}
SUITES = ("robosuite", "metaworld")


def read_template(path):
    """The template without trailing newlines/spaces, as ReadTemplate in prompt_library.cc."""
    return path.read_text(encoding="utf-8").rstrip("\r\n ")


def main():
    template = read_template(HERE / "saycan_prompt.txt")
    libraries = yaml.safe_load((HERE / "saycan_skills.yaml").read_text(encoding="utf-8"))
    tasks = yaml.safe_load((HERE / "tasks.yaml").read_text(encoding="utf-8"))["tasks"]
    out_dir = HERE / "recorded" / "gpt-4" / "saycan"
    out_dir.mkdir(parents=True, exist_ok=True)
    for task in tasks:
        if task["suite"] not in SUITES:
            continue
        skills = ANSWERS[task["name"]]  # every task of these suites must have an answer
        prompt = template.replace("{description}", task["description"], 1)
        prompt = prompt.replace("{skills}", ", ".join(libraries[task["suite"]]), 1)
        entry = {
            "model": "gpt-4",
            "temperature": 0.0,
            "system": SYSTEM,
            "prompt": prompt,
            "response": "\n".join(f"{i + 1}. {s}" for i, s in enumerate(skills)),
            "source": SOURCE + NOTES.get(task["name"], ""),
        }
        path = out_dir / f"{task['name']}.json"
        path.write_text(json.dumps(entry, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        print(path.relative_to(HERE), entry["response"].replace("\n", " | "))


if __name__ == "__main__":
    main()
