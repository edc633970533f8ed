$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  cyclimb pipeline configuration (config/config.yaml, with config/ci.yaml or any other
  --configfile / --config merged over it). Types and bounds are checked here; what a schema
  cannot say (NaN, grids, reachable saddle heights, figure ids, powers of 2) is checked
  next by cyclimb.app.config_check.
type: object
additionalProperties: false
required: [models, n_angles, figures, claims, constant_power, measured_loads, explore, sweep,
           uncertainty, published, subjects, report, resources]
definitions:
  rpm: {type: number, exclusiveMinimum: 0, maximum: 300}
  accel: {type: number, minimum: -10, maximum: 10}
  saddle: {type: number, exclusiveMinimum: 0, maximum: 200}
  mu: {type: number, minimum: 0, maximum: 1}
  models:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [printed, consistent]}
  grid:
    description: start..stop inclusive in steps of step (read by name)
    type: object
    additionalProperties: false
    required: [start, stop, step]
    properties:
      start: {$ref: "#/definitions/rpm"}
      stop: {$ref: "#/definitions/rpm"}
      step: {type: number, exclusiveMinimum: 0, maximum: 300}
  positive_grid:
    description: start..stop inclusive in steps of step, all positive (read by name)
    type: object
    additionalProperties: false
    required: [start, stop, step]
    properties:
      start: {type: number, exclusiveMinimum: 0}
      stop: {type: number, exclusiveMinimum: 0}
      step: {type: number, exclusiveMinimum: 0}
  saddle_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/saddle"}}
  option_values:
    type: object
    propertyNames:
      enum: [foot_reference, saddle_definition, pedal_load, travel_direction, knee_branch,
             com_location, anthropometry, quadratic_constant]
    additionalProperties: {type: string}
properties:
  models: {$ref: "#/definitions/models"}
  n_angles:
    description: crank angles per revolution (at most 3600, i.e. 0.1 deg; cyclimb.model.params.N_ANGLES_RANGE)
    type: integer
    minimum: 4
    maximum: 3600
  figures:
    type: object
    additionalProperties: false
    required: [saddle_pct, accel_m_s2, friction_coeff]
    properties:
      saddle_pct: {$ref: "#/definitions/saddle"}
      accel_m_s2: {$ref: "#/definitions/accel"}
      friction_coeff: {$ref: "#/definitions/mu"}
      formats:
        description: >-
          file formats of every figure (png always: the report shows it; pdf adds a vector
          copy). Absent = [png].
        type: array
        uniqueItems: true
        minItems: 1
        items: {enum: [png, pdf, svg]}
      only:
        description: restrict the run to these figure ids of data/figures.csv (empty or absent = all)
        type: array
        uniqueItems: true
        items: {type: string, pattern: "^fig[0-9]_[0-9]{2}[a-z]?$"}
  claims:
    type: object
    additionalProperties: false
    required: [saddle_scan, other_saddle_pct]
    properties:
      saddle_scan:
        type: object
        additionalProperties: false
        required: [rpm, accel_m_s2, saddle_pct]
        properties:
          rpm: {$ref: "#/definitions/rpm"}
          accel_m_s2: {$ref: "#/definitions/accel"}
          saddle_pct: {type: array, minItems: 1, items: {$ref: "#/definitions/saddle"}}
      other_saddle_pct: {type: array, items: {$ref: "#/definitions/saddle"}}
  constant_power:
    type: object
    additionalProperties: false
    required: [cadence_rpm, saddle_pct, power_factors]
    properties:
      cadence_rpm: {$ref: "#/definitions/grid"}
      saddle_pct: {type: array, minItems: 1, items: {$ref: "#/definitions/saddle"}}
      power_factors:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
  measured_loads:
    type: object
    additionalProperties: false
    required: [saddle_pct, kautz_cadence_source]
    properties:
      saddle_pct: {type: array, minItems: 1, items: {$ref: "#/definitions/saddle"}}
      kautz_cadence_source: {type: string, minLength: 1}
  resources:
    description: what the uncertainty jobs ask a cluster for (results do not depend on it)
    type: object
    additionalProperties: false
    required: [uq_chunk, uq_sobol]
    properties:
      uq_chunk:
        type: object
        additionalProperties: false
        required: [mem_mb, runtime]
        properties:
          mem_mb: {type: integer, minimum: 1}
          runtime: {type: integer, minimum: 1, description: minutes}
      uq_sobol:
        type: object
        additionalProperties: false
        required: [mem_mb, threads]
        properties:
          mem_mb: {type: integer, minimum: 1}
          threads: {type: integer, minimum: 1, maximum: 256}
  subjects:
    type: object
    additionalProperties: false
    required: [model_averages, bootstrap_resamples]
    properties:
      bootstrap_resamples:
        description: subject-bootstrap resamples of the Firth odds ratios (cyclimb.evidence.stats_ordinal.bootstrap_firth)
        type: integer
        minimum: 20
        maximum: 100000
      model_averages:
        type: object
        additionalProperties: false
        required: [rpm, accel_m_s2, saddle_pct]
        properties:
          rpm: {$ref: "#/definitions/rpm"}
          accel_m_s2: {$ref: "#/definitions/accel"}
          saddle_pct: {type: array, minItems: 1, uniqueItems: true,
                       items: {$ref: "#/definitions/saddle"}}
  report:
    type: object
    additionalProperties: false
    required: [diagram_crank_angle_deg, diagram_saddle_pct]
    properties:
      diagram_crank_angle_deg:
        description: crank angle [deg] of the report's labelled linkage diagram
        type: number
        minimum: 0
        exclusiveMaximum: 360
      # saddle height [%] of the diagram (the consistent model must reach it)
      diagram_saddle_pct: {$ref: "#/definitions/saddle"}
  explore:
    type: object
    additionalProperties: false
    required: [rpm, accel_m_s2, saddle_pct, frames, dpi, fps, page_crank_angle_deg, page_model]
    properties:
      rpm: {$ref: "#/definitions/rpm"}
      accel_m_s2: {$ref: "#/definitions/accel"}
      saddle_pct: {$ref: "#/definitions/saddle"}
      frames: {type: integer, minimum: 4, maximum: 360, description: frames per revolution}
      dpi: {type: integer, minimum: 20, maximum: 300}
      fps: {type: integer, minimum: 1, maximum: 60, description: frames per second}
      page_crank_angle_deg:
        description: crank angle [deg] at which the report's explorer page first draws the linkage (the nearest of the sweep's crank angles)
        type: number
        minimum: 0
        exclusiveMaximum: 360
      page_model:
        description: the model the explorer page shows first (one of models)
        enum: [printed, consistent]
  sweep:
    type: object
    additionalProperties: false
    required: [profile_rpm, profile_accel_m_s2, accel_m_s2, saddle_pct, cadence_rpm, friction_coeff,
               substitute_unreachable]
    properties:
      profile_rpm: {type: array, minItems: 1, items: {$ref: "#/definitions/rpm"}}
      profile_accel_m_s2: {type: array, minItems: 1, items: {$ref: "#/definitions/accel"}}
      accel_m_s2: {type: array, minItems: 2, items: {$ref: "#/definitions/accel"}}
      saddle_pct: {type: array, minItems: 2, items: {$ref: "#/definitions/saddle"}}
      friction_coeff: {type: array, minItems: 2, items: {$ref: "#/definitions/mu"}}
      cadence_rpm: {$ref: "#/definitions/grid"}
      substitute_unreachable:
        description: compute an unreachable thesis saddle height at the nearest reachable one (E-REACH)
        type: boolean
  external_mirror:
    description: >
      folder holding a copy of the external files (relative to the project); "" or null
      downloads them (or uses $CYCLIMB_EXTERNAL_MIRROR when set)
    type: [string, "null"]
  uncertainty:
    type: object
    additionalProperties: false
    required: [inputs, models, conditions, claims, monte_carlo, sensitivity]
    properties:
      inputs: {type: string, pattern: "^[A-Za-z0-9_.-]+\\.csv$"}
      models: {$ref: "#/definitions/models"}
      conditions:
        type: object
        additionalProperties: false
        required: [claim_rpm, sobol_saddle_pct]
        properties:
          claim_rpm: {$ref: "#/definitions/rpm"}
          sobol_saddle_pct: {$ref: "#/definitions/saddle"}
      claims:
        type: object
        additionalProperties: false
        required: [knee_crossing_rpm, hip_crossing_rpm, cadence_tolerance_rpm,
                   recreation_saddle_pct, competition_saddle_pct]
        properties:
          knee_crossing_rpm: {$ref: "#/definitions/rpm"}
          hip_crossing_rpm: {$ref: "#/definitions/rpm"}
          cadence_tolerance_rpm: {type: number, minimum: 0, maximum: 300}
          recreation_saddle_pct: {$ref: "#/definitions/saddle_range"}
          competition_saddle_pct: {$ref: "#/definitions/saddle_range"}
      monte_carlo:
        type: object
        additionalProperties: false
        required: [seed, n_samples, n_chunks, batch]
        properties:
          seed: {type: integer, minimum: 0}
          n_samples: {type: integer, minimum: 1}
          n_chunks:
            description: Snakemake jobs per model (cyclimb.app.config_check.MAX_CHUNKS)
            type: integer
            minimum: 1
            maximum: 1000
          batch: {type: integer, minimum: 1}
      sensitivity:
        type: object
        additionalProperties: false
        required: [seed, base_samples, num_resamples, conf_level, fixed]
        properties:
          seed: {type: integer, minimum: 0}
          base_samples:
            description: Saltelli base samples N, a power of 2 (checked by cyclimb.app.config_check)
            type: integer
            minimum: 2
            maximum: 65536
          num_resamples: {type: integer, minimum: 10}
          conf_level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          fixed:
            type: object
            additionalProperties: false
            properties:
              consistent: {$ref: "#/definitions/option_values"}
              printed: {$ref: "#/definitions/option_values"}
  published:
    type: object
    additionalProperties: false
    required: [readings, cadence_rpm, power_W, unstated_power_W, crank_length_mm,
               n_angles_work, kautz_cadence_rpm, ericson_condition]
    properties:
      readings:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [foot_reference, saddle_definition, saddle_pct]
          properties:
            foot_reference: {enum: [vertical, horizontal]}
            saddle_definition: {enum: [vertical, hypotenuse, hip_to_pedal]}
            saddle_pct: {$ref: "#/definitions/saddle"}
      cadence_rpm: {$ref: "#/definitions/grid"}
      power_W: {$ref: "#/definitions/positive_grid"}
      unstated_power_W: {$ref: "#/definitions/positive_grid"}
      crank_length_mm: {$ref: "#/definitions/positive_grid"}
      n_angles_work: {type: integer, minimum: 72, maximum: 3600}
      kautz_cadence_rpm: {$ref: "#/definitions/rpm"}
      ericson_condition:
        type: object
        additionalProperties: false
        required: [power_W, cadence_rpm]
        properties:
          power_W: {type: number, exclusiveMinimum: 0}
          cadence_rpm: {$ref: "#/definitions/rpm"}
