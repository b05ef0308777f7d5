# The TurtleBot signature: what the robot can do (actions) and sense (conditions).
# Frames: x forward, y left, theta counter-clockwise; metres and radians.
# Later layers rely on these names and argument orders exactly.
robot: TurtleBot
actions:
  - name: Move
    meaning: relative motion in the robot's frame; reach (dx, dy) and end turned by dtheta from the starting heading
    params:
      - {name: dx, type: number, unit: m, meaning: forward distance (negative backs up)}
      - {name: dy, type: number, unit: m, meaning: leftward distance (negative is right)}
      - {name: dtheta, type: number, unit: rad, meaning: "turn, counter-clockwise positive"}
      - {name: v, type: number, unit: m/s, min: 0, max: 0.7, meaning: linear speed cap}
      - {name: w, type: number, unit: rad/s, min: 0, max: 3.0, meaning: angular speed cap}
  - name: Say
    meaning: speak the text
    params:
      - {name: text, type: string, meaning: what to say}
  - name: Photo
    meaning: take a picture with the robot's camera
    params: []
  - name: Navigate
    meaning: drive to the named landmark and stop in front of it, around walls and through doorways
    params:
      - {name: landmark, type: string, landmark: true, meaning: where to go}
  - name: Face
    meaning: "turn to an absolute heading: 0 east, pi/2 north, pi west, -pi/2 south"
    params:
      - {name: heading, type: number, unit: rad, min: -6.283185307179586, max: 6.283185307179586, meaning: compass heading}
  - name: LookAt
    meaning: turn in place to face the named landmark (its nearest point), so a photo after it is of that landmark
    params:
      - {name: landmark, type: string, landmark: true, meaning: what to face}
  - name: Wait
    meaning: stand still
    params:
      - {name: seconds, type: number, unit: s, min: 0, meaning: how long}
  - name: Ask
    meaning: >-
      ask a person a question and hear their answer, one of the choices; the person is named, or '' for whoever
      is here.  Keep the answer with `-> K`; it is "not here" when nobody was there to answer, and a question
      the person has no answer for goes to the teacher
    params:
      - {name: person, type: string, person: true, meaning: "who to ask ('' for whoever is here)"}
      - {name: question, type: string, meaning: what to ask}
      - {name: choices, type: choices, meaning: "the answers it takes, e.g. [\"yes\", \"no\"]"}
    result_from: choices
    result_values: [not here]
  - name: LookFor
    meaning: >-
      turn round once where it stands, looking with the camera for anything of a kind (a first-aid kit, a
      person) in the room; keep yes or no with `-> K`
    params:
      - {name: kind, type: string, kind: true, meaning: "what kind of thing, e.g. first-aid kit, person"}
    result_values: ["yes", "no"]
conditions:
  - name: Stop
    meaning: the robot is within d metres of the landmark
    params:
      - {name: d, type: number, unit: m, min: 0, meaning: distance}
      - {name: landmark, type: string, landmark: true, meaning: which landmark}
  - name: Visible
    meaning: the landmark is in the camera's view and not hidden
    params:
      - {name: landmark, type: string, landmark: true, meaning: which landmark}
  - name: Obstacle
    meaning: something is within d metres in the direction of travel (ahead when standing)
    params:
      - {name: d, type: number, unit: m, min: 0, meaning: distance}
  - name: Told
    meaning: the person said this word while the task runs
    params:
      - {name: word, type: string, meaning: the word to listen for}
  - name: Asked
    meaning: the person answers yes when the robot asks the question during the run
    params:
      - {name: question, type: string, meaning: the question to ask}
