# The bad-input corpus: every case is a campaign a user could write, and what fqcheck must
# say about it.  run_corpus.py (test_bad_inputs.py) builds each case in a fresh directory
#
#     campaign/specs/case.yaml     the spec text below
#     campaign/data/...            files: {path: {csv: recipe} | {text: ...} | {hex: ...}
#                                         | {dir: true} | {symlink: target} | {h5: recipe}
#                                         | {raw_floats: column}} (recipes: csvgen.py and
#                                         h5gen.py in tests/reliability; "{campaign}" in a
#                                         target or recipe is the campaign directory)
#     campaign/out/                a previous report (its marker and sentinel files) that
#                                  must survive
#
# runs `fqcheck run campaign/specs/case.yaml --out campaign/out` (or `args`; `cwd: campaign`
# runs it from the campaign folder; `env` sets environment variables; `expand: {NAME: [piece,
# count]}` writes the piece `count` times for <<NAME>> in the spec and args, `{i}` numbered)
# and, unless `args` or `run_only` is given, `fqcheck validate` on the spec, and requires:
# exit 2, exactly one stderr line "fqcheck: error: <file>:<line>: <key>: <message>",
# with expect.key (null: no key), expect.line (when given), expect.message and expect.hint
# fragments; no traceback; the campaign directory byte-identical afterwards.
#
# The default CSV (data/good.csv, recipe {}) is 60 s at 50 Hz: a chirp force through
# pos/force = 0.1*400/(s^2 + 16 s + 400).

# --- YAML itself -------------------------------------------------------------------------

- id: yaml_unclosed_bracket
  spec: |
    fqcheck: 1
    title: Unclosed flow sequence
    datasets:
      m:
        model: {num: [1], den: [1, 2, 1]
    responses:
      r: {dataset: m}
  expect: {key: null, line: 6, message: "YAML syntax error"}

- id: yaml_tab_indent
  spec: "fqcheck: 1\ntitle: Tabs\ndatasets:\n\tm:\n\t\tmodel: {num: [1], den: [1, 1]}\n"
  expect: {key: null, line: 4, message: "YAML syntax error", hint: "never tabs"}

- id: yaml_duplicate_key
  spec: |
    fqcheck: 1
    title: Duplicate fit id
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
      f: {response: r, form: second_order, range: [0.1, 10]}
  expect: {key: fits.f, line: 9, message: "duplicate key 'f' (first given on line 8)"}

- id: yaml_python_tag_never_executed
  # the file a successful os.system would create is checked by the snapshot: none appears
  spec: |
    fqcheck: 1
    title: !!python/object/apply:os.system ["touch PWNED"]
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: title, line: 2, message: "YAML tag !!python/object/apply:os.system is not allowed"}

- id: yaml_billion_laughs
  spec: |
    fqcheck: 1
    a: &a [x, x, x, x, x, x, x, x, x, x]
    b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]
    c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]
    d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]
    e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]
    f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]
    title: laughs
  # the key is wherever the count ran out (f[0][6]...), so only the line is pinned
  expect: {line: 2, message: "expands to more than 200000 nodes"}

- id: spec_empty_file
  spec: ""
  expect: {key: null, line: 1, message: "the spec is empty", hint: "fqcheck: 1"}

- id: spec_binary_garbage
  spec_hex: "89504e470d0a1a0a0000000d4948445200000001"
  expect: {key: null, line: 3, message: "NUL bytes"}

- id: spec_not_utf8
  spec_hex: "66716368 6563 6b3a2031 0a746974 6c653a20 e9e9e9 0a"
  expect: {key: null, line: 2, message: "not UTF-8"}

- id: spec_is_a_list
  spec: |
    - fqcheck: 1
    - title: a list, not a mapping
  expect: {key: null, line: 1, message: "must be a mapping of keys"}

- id: spec_missing
  args: [run, "{campaign}/specs/nothere.yaml", --out, "{out}"]
  spec: "fqcheck: 1\n"
  expect: {key: null, file: "nothere.yaml", message: "spec file not found"}

- id: spec_is_a_directory
  files: {specs/adir.yaml: {dir: true}}
  args: [run, "{campaign}/specs/adir.yaml", --out, "{out}"]
  spec: "fqcheck: 1\n"
  # a directory named like a spec file is a mistake, not a programme (fqcheck run specs/)
  expect: {key: null, file: "adir.yaml", message: "is a directory, not a spec file"}

# --- types and values ----------------------------------------------------------------------

- id: schema_version
  spec: |
    fqcheck: 2
    title: From the future
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: fqcheck, line: 1, message: "schema version 2 is not supported"}

- id: title_not_a_string
  spec: |
    fqcheck: 1
    title: 42
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: title, line: 2, message: "must be a valid string"}

- id: range_is_a_string
  spec: |
    fqcheck: 1
    title: Range as text
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: "0.3-30"}
  expect: {key: fits.f.range, line: 8, message: "0.3-30"}

- id: range_reversed
  spec: |
    fqcheck: 1
    title: Range reversed
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [30, 0.3]}
  expect: {key: fits.f.range, line: 8, message: "needs lo < hi"}

- id: sample_rate_is_a_word
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Rate as a word
    datasets:
      flt:
        file: ../data/good.csv
        sample_rate_hz: fifty
        channels:
          F: {column: force}
          d: {column: pos}
  expect: {key: datasets.flt.sample_rate_hz, line: 6, message: "'fifty'"}

- id: coherence_threshold_out_of_range
  spec: |
    fqcheck: 1
    title: Coherence 1.5
    settings: {coherence_threshold: 1.5}
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: settings.coherence_threshold, line: 3, message: "less than 1"}

- id: bool_is_not_a_number
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: scale true
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force, scale: true}
          d: {column: pos}
  expect: {key: datasets.flt.channels.F.scale, line: 7, message: "must be a valid number"}

- id: nan_literal_in_model
  spec: |
    fqcheck: 1
    title: NaN coefficient
    datasets:
      m: {model: {num: [.nan], den: [1, 1]}}
  expect: {key: "datasets.m.model.num[0]", line: 4, message: "finite number"}

- id: model_den_all_zero
  spec: |
    fqcheck: 1
    title: Zero denominator
    datasets:
      m: {model: {num: [1], den: [0, 0]}}
  expect: {key: datasets.m.model.den, line: 4, message: "den must have a non-zero coefficient"}

- id: state_space_shapes
  spec: |
    fqcheck: 1
    title: Bad state space
    datasets:
      m:
        model: {A: [[-1, 0], [0, -2]], B: [[1]], C: [[1, 0]], D: [[0]]}
  expect: {key: datasets.m.model, line: 5, message: "B must be 2xm"}

- id: required_level_bool
  spec: |
    fqcheck: 1
    title: Level yes
    settings: {required_level: yes}
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: settings.required_level, line: 3, message: "1, 2 or 3"}

# --- unknown, misspelt and missing keys ----------------------------------------------------

- id: misspelt_channel_key
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: unit for units
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force, unit: lb}
          d: {column: pos}
  expect: {key: datasets.flt.channels.F.unit, line: 7, message: "unknown key 'unit'",
           hint: "did you mean 'units'?"}

- id: misspelt_top_level_section
  spec: |
    fqcheck: 1
    title: chekcs
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    chekcs:
      - {criterion: cap, response: r}
  expect: {key: chekcs, line: 7, message: "unknown key 'chekcs'", hint: "did you mean 'checks'?"}

- id: misspelt_required_key_reported_first
  spec: |
    fqcheck: 1
    title: respnse
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {respnse: r, form: second_order, range: [0.3, 30]}
  expect: {key: fits.f.respnse, line: 8, message: "unknown key 'respnse'",
           hint: "did you mean 'response'?"}

- id: missing_title
  spec: |
    fqcheck: 1
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: title, message: "required key 'title' is missing"}

- id: missing_datasets
  spec: |
    fqcheck: 1
    title: No data
  expect: {key: datasets, message: "required key 'datasets' is missing"}

- id: missing_fit_range
  spec: |
    fqcheck: 1
    title: No range
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order}
  expect: {key: fits.f.range, line: 8, message: "required key 'range' is missing"}

- id: missing_channel_column
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Channel without a column
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {units: lb}
          d: {column: pos}
  expect: {key: datasets.flt.channels.F.column, line: 7, message: "required key 'column'"}

- id: dataset_two_kinds
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Both file and model
    datasets:
      flt:
        file: ../data/good.csv
        model: {num: [1], den: [1, 1]}
        channels: {F: {column: force}}
  expect: {key: datasets.flt, line: 4, message: "exactly one of file, model, simulate"}

- id: check_fit_and_response
  spec: |
    fqcheck: 1
    title: Two subjects
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: muad, fit: f, response: r}
  expect: {key: "checks[0]", line: 10, message: "exactly one of 'fit' or 'response'"}

# --- references ----------------------------------------------------------------------------

- id: response_unknown_dataset
  spec: |
    fqcheck: 1
    title: Wrong dataset id
    datasets:
      flight: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: flihgt}
  expect: {key: responses.r.dataset, line: 6, message: "no dataset 'flihgt'",
           hint: "did you mean 'flight'?"}

- id: fit_unknown_response
  spec: |
    fqcheck: 1
    title: Wrong response id
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      pitch: {dataset: m}
    fits:
      f: {response: ptich, form: second_order, range: [0.3, 30]}
  expect: {key: fits.f.response, line: 8, message: "no response 'ptich'", hint: "'pitch'"}

- id: check_unknown_fit
  spec: |
    fqcheck: 1
    title: Wrong fit id
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      column: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: muad, fit: colum}
  expect: {key: "checks[0].fit", line: 10, message: "no fit 'colum'", hint: "'column'"}

- id: comparison_unknown_candidate
  spec: |
    fqcheck: 1
    title: Wrong candidate
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    comparisons:
      - {kind: redesign_transparency, baseline: f, candidate: g}
  expect: {key: "comparisons[0].candidate", line: 10, message: "no fit or response 'g'"}

- id: fixed_from_missing_fit
  spec: |
    fqcheck: 1
    title: Fixed from a fit that does not exist
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {zeta: fits.nofit.zeta}}
  expect: {key: fits.f.fixed.zeta, line: 8, message: "no fit 'nofit'"}

- id: fixed_from_missing_result_parameter
  spec: |
    fqcheck: 1
    title: Fixed from a parameter the other fit does not have
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      a: {response: r, form: second_order, range: [0.3, 30]}
      b: {response: r, form: second_order, range: [0.3, 30], fixed: {zeta: fits.a.zeta_sp}}
  expect: {key: fits.b.fixed.zeta, line: 9, message: "has no parameter 'zeta_sp'",
           hint: "did you mean 'zeta'?"}

- id: fixed_from_missing_phugoid
  spec: |
    fqcheck: 1
    title: Phugoid that does not exist
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: pitch_rate_4th, range: [0.1, 10], fixed: {omega_ph: phugoid.ph.omega}}
  expect: {key: fits.f.fixed.omega_ph, line: 8, message: "no phugoid identification 'ph'"}

- id: circular_fixed_references
  spec: |
    fqcheck: 1
    title: a needs b needs a
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      a: {response: r, form: second_order, range: [0.3, 30], fixed: {zeta: fits.b.zeta}}
      b: {response: r, form: second_order, range: [0.3, 30], fixed: {omega: fits.a.omega}}
  expect: {key: fits.b.fixed.omega, line: 9, message: "circular reference between fits: a -> b -> a",
           hint: "fix one of these values"}

- id: self_reference
  spec: |
    fqcheck: 1
    title: a needs a
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      a: {response: r, form: second_order, range: [0.3, 30], fixed: {zeta: fits.a.omega}}
  expect: {key: fits.a.fixed.zeta, line: 8, message: "from its own result"}

- id: response_unknown_channel
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Channel id typo
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r: {dataset: flt, input: F, output: dd}
  expect: {key: responses.r.output, line: 10, message: "has no channel 'dd'",
           hint: "did you mean 'd'?"}

- id: simulate_from_model_dataset
  spec: |
    fqcheck: 1
    title: Simulation driven by a model
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
      s:
        simulate: {model: {num: [1], den: [1, 1]}, input: {dataset: m, channel: F}, output: y}
  expect: {key: datasets.s.simulate.input.dataset, line: 6, message: "is not measured time histories"}

# --- files -----------------------------------------------------------------------------------

- id: data_file_missing
  spec: |
    fqcheck: 1
    title: Missing file
    datasets:
      flt:
        file: ../data/flight_7.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "'../data/flight_7.csv' does not exist"}

- id: data_file_is_a_directory
  files: {data/adir.csv: {dir: true}}
  spec: |
    fqcheck: 1
    title: Directory in place of a file
    datasets:
      flt:
        file: ../data/adir.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "is a directory"}

- id: data_file_unreadable
  # chmod 000 means nothing to root (CI runs as root): the runner skips this case there
  files: {data/locked.csv: {csv: {}, mode: 0}}
  spec: |
    fqcheck: 1
    title: Unreadable file
    datasets:
      flt:
        file: ../data/locked.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "permission denied"}

- id: data_file_binary_garbage
  files: {data/garbage.csv: {hex: "7f454c4602010100000000000000000003003e00"}}
  spec: |
    fqcheck: 1
    title: Binary garbage
    datasets:
      flt:
        file: ../data/garbage.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "binary content"}

- id: data_file_not_utf8
  files: {data/latin1.csv: {hex: "74696d652c666f7263650a302c e9 0a"}}
  spec: |
    fqcheck: 1
    title: Latin-1 CSV
    datasets:
      flt:
        file: ../data/latin1.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "not a UTF-8 CSV"}

- id: data_file_empty
  files: {data/empty.csv: {text: ""}}
  spec: |
    fqcheck: 1
    title: Empty CSV
    datasets:
      flt:
        file: ../data/empty.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "empty"}

- id: data_file_header_only
  files: {data/header.csv: {csv: {header_only: true}}}
  spec: |
    fqcheck: 1
    title: Header, no rows
    datasets:
      flt:
        file: ../data/header.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "no data rows"}

- id: data_file_mat_garbage
  files: {data/flight.mat: {text: "time,force\n0,1\n"}}
  spec: |
    fqcheck: 1
    title: CSV text named .mat
    datasets:
      flt:
        file: ../data/flight.mat
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "flight.mat"}

- id: data_file_hdf5_garbage
  files: {data/flight.h5: {hex: "00010203040506070809"}}
  spec: |
    fqcheck: 1
    title: Garbage named .h5
    datasets:
      flt:
        file: ../data/flight.h5
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "flight.h5"}

- id: data_file_outside_campaign
  spec: |
    fqcheck: 1
    title: Escaping the campaign
    datasets:
      flt:
        file: ../../../etc/passwd.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "outside the campaign directory",
           hint: "allow_outside_paths: true"}

- id: data_file_absolute_outside
  spec: |
    fqcheck: 1
    title: Absolute path elsewhere
    datasets:
      flt:
        file: /etc/hostname.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "outside the campaign directory"}

- id: data_file_unknown_extension
  files: {data/flight.txt: {csv: {}}}
  spec: |
    fqcheck: 1
    title: .txt
    datasets:
      flt:
        file: ../data/flight.txt
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "cannot tell the format", hint: "format:"}

# --- data content ------------------------------------------------------------------------------

- id: missing_column
  files: {data/good.csv: {csv: {drop_column: pos}}}
  spec: |
    fqcheck: 1
    title: No pos column
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
  expect: {key: datasets.flt.channels.d.column, line: 8, message: "no column 'pos'"}

- id: misspelt_column
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Column typo
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: forse}
  expect: {key: datasets.flt.channels.F.column, line: 7, message: "no column 'forse'",
           hint: "did you mean 'force'?"}

- id: missing_time_column
  files: {data/good.csv: {csv: {rename_column: [time, t]}}}
  spec: |
    fqcheck: 1
    title: No time column
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.time, line: 4, message: "no column 'time'"}

- id: non_numeric_value
  files: {data/good.csv: {csv: {set: [{column: force, t: 12.0, value: "12,5"}]}}}
  spec: |
    fqcheck: 1
    title: Comma decimal (ragged)
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.file, line: 5, message: "ragged row"}

- id: non_numeric_word
  files: {data/good.csv: {csv: {set: [{column: pos, t: 12.0, value: "ERR"}]}}}
  spec: |
    fqcheck: 1
    title: Word in a number column
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
  expect: {key: datasets.flt.channels.d.column, line: 8, message: "'ERR' is not a number"}

- id: nan_in_channel
  files: {data/good.csv: {csv: {set: [{column: force, t: 30.0, value: nan}]}}}
  spec: |
    fqcheck: 1
    title: NaN
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
  expect: {key: datasets.flt.channels.F.column, line: 7, message: "not finite) at sample 1500",
           hint: "segments"}

- id: inf_in_channel
  files: {data/good.csv: {csv: {set: [{column: pos, t: 2.0, value: inf}]}}}
  spec: |
    fqcheck: 1
    title: Inf
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
  expect: {key: datasets.flt.channels.d.column, line: 8, message: "is inf (not finite)"}

- id: nan_in_time
  files: {data/good.csv: {csv: {set: [{column: time, t: 10.0, value: nan}]}}}
  spec: |
    fqcheck: 1
    title: NaN time stamp
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.time, line: 4, message: "time stamp at sample 500 is nan"}

- id: dropout_gap
  files: {data/good.csv: {csv: {delete_rows: [20.0, 21.0]}}}
  spec: |
    fqcheck: 1
    title: One second missing
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.time, line: 4, message: "about 50 sample(s) missing",
           hint: "segments that avoid the dropout"}

- id: time_goes_back
  files: {data/good.csv: {csv: {swap_rows_at: 5.0}}}
  spec: |
    fqcheck: 1
    title: Swapped rows
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.time, line: 4, message: "time goes back at sample 251"}

- id: time_repeats
  files: {data/good.csv: {csv: {repeat_row_at: 5.0}}}
  spec: |
    fqcheck: 1
    title: Duplicated row
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.time, line: 4, message: "time repeats at sample 251"}

- id: jittered_time
  files: {data/good.csv: {csv: {jitter: 0.2}}}
  spec: |
    fqcheck: 1
    title: Jittery clock
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
  expect: {key: datasets.flt.time, line: 4, message: "non-uniform sampling"}

- id: declared_rate_mismatch
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: 100 Hz declared, 50 Hz recorded
    datasets:
      flt:
        file: ../data/good.csv
        sample_rate_hz: 100
        channels: {F: {column: force}}
  expect: {key: datasets.flt.sample_rate_hz, line: 6, message: "declared 100 Hz, but the time stamps give 50 Hz"}

- id: segment_outside_record
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Segment past the end
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
        segments: [[0, 20], [40, 75]]
  expect: {key: "datasets.flt.segments[1]", line: 7, message: "is not inside the usable record"}

- id: segment_empty
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Segment holding one sample
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
        segments: [[10, 10.005]]
  expect: {key: "datasets.flt.segments[0]", line: 7, message: "holds 1 sample(s)"}

- id: segments_overlap
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Overlapping segments
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
        segments: [[0, 30], [20, 50]]
  expect: {key: datasets.flt.segments, line: 7, message: "overlap"}

- id: delay_longer_than_record
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Sensor delay of 40 s
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force, delay: 40}}
  expect: {key: datasets.flt.channels.F.delay, line: 6, message: "not a plausible sensor delay"}

- id: record_too_short_for_any_band
  files: {data/short.csv: {csv: {duration_s: 0.2}}}
  spec: |
    fqcheck: 1
    title: 0.2 s of data
    datasets:
      flt:
        file: ../data/short.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r: {dataset: flt, input: F, output: d}
  expect: {key: responses.r.omega, line: 10, message: "supports no band"}

# --- fits ----------------------------------------------------------------------------------------

- id: fit_range_outside_band
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Fit above what 50 Hz supports
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r: {dataset: flt, input: F, output: d}
    fits:
      f: {response: r, form: second_order, range: [100, 300]}
  expect: {key: fits.f.range, line: 12, message: "100"}

- id: fit_range_no_coherent_point
  files: {data/noise.csv: {csv: {replace_with_noise: pos}}}
  spec: |
    fqcheck: 1
    title: Output unrelated to input
    datasets:
      flt:
        file: ../data/noise.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r: {dataset: flt, input: F, output: d}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
  expect: {key: fits.f.range, line: 12, message: "coheren"}

- id: unknown_form
  spec: |
    fqcheck: 1
    title: Form typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: secnd_order, range: [0.3, 30]}
  expect: {key: fits.f.form, line: 8, message: "unknown LOES form 'secnd_order'",
           hint: "did you mean 'second_order'?"}

- id: unknown_fixed_parameter
  spec: |
    fqcheck: 1
    title: Parameter typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {omgea: 20}}
  expect: {key: fits.f.fixed.omgea, line: 8, message: "has no parameter 'omgea'",
           hint: "did you mean 'omega'?"}

- id: fixed_parameter_of_another_form
  spec: |
    fqcheck: 1
    title: Phugoid parameter on a second-order form
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {omega_ph: 0.1}}
  expect: {key: fits.f.fixed.omega_ph, line: 8, message: "has no parameter 'omega_ph'"}

- id: bounds_of_unknown_parameter
  spec: |
    fqcheck: 1
    title: Bounds on a parameter the form lacks
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: first_over_first, range: [0.3, 30], bounds: {zeta: [0, 1]}}
  expect: {key: fits.f.bounds.zeta, line: 8, message: "has no parameter 'zeta'"}

- id: fixed_value_is_text
  spec: |
    fqcheck: 1
    title: Fixed value not a number
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {tau: zero}}
  expect: {key: fits.f.fixed.tau, line: 8, message: "neither a number nor a reference"}

# --- criteria, boundaries, options, comparisons --------------------------------------------------

- id: unknown_criterion
  spec: |
    fqcheck: 1
    title: Criterion typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    checks:
      - {criterion: bandwith, response: r}
  expect: {key: "checks[0].criterion", line: 8, message: "unknown criterion 'bandwith'",
           hint: "did you mean 'bandwidth'?"}

- id: unknown_boundary_set
  spec: |
    fqcheck: 1
    title: Boundary set typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: equivalent_time_delay, fit: f, boundaries: mil-std-1797b}
  expect: {key: "checks[0].boundaries", line: 10, message: "no shipped boundary set 'mil-std-1797b'"}

- id: inline_boundary_not_a_number
  spec: |
    fqcheck: 1
    title: Inline boundary with a word
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - criterion: equivalent_time_delay
        fit: f
        boundaries:
          equivalent_time_delay.level_1.tau: {value: [null, short], source: company}
  expect: {key: "checks[0].boundaries.equivalent_time_delay.level_1.tau.value", line: 12,
           message: "expected a number, got 'short'"}

- id: inline_boundary_bad_confidence
  spec: |
    fqcheck: 1
    title: Inline boundary with an unknown confidence tag
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - criterion: equivalent_time_delay
        fit: f
        boundaries:
          equivalent_time_delay.level_1.tau: {value: [null, 0.12], confidence: sure}
  expect: {key: "checks[0].boundaries.equivalent_time_delay.level_1.tau.confidence", line: 12,
           message: "confidence must be one of"}

- id: inline_boundary_malformed_polygon
  spec: |
    fqcheck: 1
    title: Polygon vertex with three numbers
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - criterion: equivalent_time_delay
        fit: f
        boundaries:
          equivalent_time_delay.level_1.tau: [[0, 1], [1, 2, 3], [2, 0]]
  expect: {key: "checks[0].boundaries.equivalent_time_delay.level_1.tau.value", line: 12,
           message: "polygon vertex 1 must be [x, y]"}

- id: unknown_criterion_option
  spec: |
    fqcheck: 1
    title: Option typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: muad, fit: f, options: {muad_bnd: [0.1, 10]}}
  expect: {key: "checks[0].options.muad_bnd", line: 10, message: "unknown criterion option"}

- id: criterion_option_wrong_type
  spec: |
    fqcheck: 1
    title: Option of the wrong type
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: muad, fit: f, options: {muad_band: [low, high]}}
  expect: {key: "checks[0].options.muad_band", line: 10, message: "muad_band"}

- id: comparison_unknown_tolerance
  spec: |
    fqcheck: 1
    title: Tolerance typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    comparisons:
      - {kind: redesign_transparency, baseline: f, candidate: f, tolerances: {gian_db: 1}}
  expect: {key: "comparisons[0].tolerances.gian_db", line: 10, message: "unknown key 'gian_db'"}
- id: comparison_muad_sigma_replaced_by_confidence
  spec: |
    fqcheck: 1
    title: A tolerance that let noise pass a difference
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    comparisons:
      - {kind: redesign_transparency, baseline: f, candidate: f, tolerances: {muad_sigma: 2}}
  expect: {key: "comparisons[0].tolerances", line: 10, message: "settings.confidence"}
- id: settings_confidence_out_of_range
  spec: |
    fqcheck: 1
    title: A confidence of one would never pass anything
    settings: {confidence: 1.0}
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
  expect: {key: "settings.confidence", line: 3, message: "less than 1"}
- id: check_required_not_a_boolean
  spec: |
    fqcheck: 1
    title: required must be true or false
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: muad, fit: f, required: "no"}
  expect: {key: "checks[0].required", line: 10, message: "boolean"}

- id: comparison_unknown_kind
  spec: |
    fqcheck: 1
    title: Comparison kind typo
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
    comparisons:
      - {kind: redesign, baseline: r, candidate: r}
  expect: {key: "comparisons[0].kind", line: 8, message: "redesign"}

# --- output directory ----------------------------------------------------------------------------

- id: out_under_a_regular_file
  files: {blocker: {text: "a regular file where a directory is needed\n"}}
  args: [run, "{spec}", --out, "{campaign}/blocker/report"]
  spec: |
    fqcheck: 1
    title: Out under a file
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
  expect: {key: "--out", file: "blocker/report", message: "blocker is a file, not a directory"}

- id: out_is_a_regular_file
  files: {blocker: {text: "a regular file where a directory is needed\n"}}
  args: [run, "{spec}", --out, "{campaign}/blocker"]
  spec: |
    fqcheck: 1
    title: Out is a file
    datasets:
      m: {model: {num: [1], den: [1, 2, 1]}}
    responses:
      r: {dataset: m}
  expect: {key: "--out", file: "blocker", message: "exists and is not a directory"}

# --- found by fuzzing --------------------------------------------------------------------------

- id: negative_true_airspeed
  spec: |
    fqcheck: 1
    title: V_tas below zero
    datasets:
      sp:
        model: {num: [3.0, 2.1], den: [1, 2.8, 4.0], delay: 0.05}
        condition: {config: cruise, V_tas_mps: -120}
    responses:
      sp: {dataset: sp}
    fits:
      sp: {response: sp, form: pitch_rate_sp, range: [0.3, 10]}
    checks:
      - {criterion: cap, fit: sp}
  expect: {key: datasets.sp.condition.V_tas_mps, line: 6, message: "must be positive, got -120"}

- id: control_character_in_spec
  spec: "fqcheck: 1\ntitle: bell \x07 here\ndatasets:\n  m: {model: {num: [1], den: [1, 1]}}\n"
  expect: {key: null, line: 2, message: "U+0007 is not allowed in YAML"}

# --- record handling and conditioning (channels.<c>.time, filter_removed, conditioned_on) -------

- id: spec_conditioned_on_unknown_channel
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Conditioned on a channel that is not declared
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r: {dataset: flt, input: F, output: d, conditioned_on: FF}
  expect: {key: responses.r.conditioned_on, line: 10, message: "has no channel 'FF'",
           hint: "did you mean 'F'?"}

- id: spec_conditioned_on_its_own_output
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Conditioned on the output
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r: {dataset: flt, input: F, output: d, conditioned_on: d}
  expect: {key: responses.r.conditioned_on, line: 10, message: "must be a second input"}

- id: spec_conditioned_on_model_dataset
  spec: |
    fqcheck: 1
    title: An analytic model has nothing to condition on
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
    responses:
      r:
        dataset: m
        conditioned_on: u2
  expect: {key: responses.r.conditioned_on, line: 8, message: "its response takes no 'conditioned_on'"}

- id: spec_filter_cutoff_above_nyquist
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A 30 Hz low-pass in 50 Hz data
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r:
        dataset: flt
        input: F
        output: d
        filter_removed: {kind: lowpass, cutoff_hz: 30, order: 4}
  expect: {key: responses.r.filter_removed.cutoff_hz, line: 14,
           message: "cutoff_hz 30 Hz is not below the Nyquist frequency 25 Hz"}

- id: spec_filter_unknown_kind
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Only a low-pass is known
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r:
        dataset: flt
        input: F
        output: d
        filter_removed: {kind: notch, cutoff_hz: 5}
  expect: {key: responses.r.filter_removed.kind, line: 14, message: "lowpass"}

- id: spec_filter_applied_to_typo
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: applied_to misspelt
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    responses:
      r:
        dataset: flt
        input: F
        output: d
        filter_removed: {kind: lowpass, cutoff_hz: 5, applied_to: outptu}
  expect: {key: responses.r.filter_removed.applied_to, line: 14, message: "'output'",
           hint: "did you mean 'output'?"}

- id: spec_channel_time_is_its_column
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A channel that is its own time
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos, time: pos}
  expect: {key: datasets.flt.channels.d.time, line: 8, message: "names its own column 'pos'"}

- id: spec_channel_own_time_everywhere
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: No channel on the dataset's time base
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force, time: time}
          d: {column: pos, time: time}
  expect: {key: datasets.flt.channels.F.time, line: 7, message: "at least one must be on the dataset's time base"}

- id: data_channel_own_time_column_missing
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: The channel's time column is not in the file
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos, time: t_databus}
    responses:
      r: {dataset: flt, input: F, output: d}
  expect: {key: datasets.flt.channels.d.time, line: 8, message: "t_databus"}

- id: data_channel_own_time_not_increasing
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A channel's time column that is not a time (the force)
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos, time: force}
    responses:
      r: {dataset: flt, input: F, output: d}
  expect: {key: datasets.flt.channels.d.time, line: 8, message: "strictly increasing"}

# --- timing checks (timing_checks) ----------------------------------------------------------

- id: spec_timing_unknown_dataset
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A timing check on a dataset that is not there
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - {dataset: fltt, input: F, output: d}
  expect: {key: "timing_checks[0].dataset", line: 10, message: "no dataset 'fltt'",
           hint: "did you mean 'flt'?"}

- id: spec_timing_unknown_channel
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A timing check on a channel that is not declared
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - dataset: flt
        input: F
        output: dd
  expect: {key: "timing_checks[0].output", line: 12, message: "dataset 'flt' has no channel 'dd'",
           hint: "did you mean 'd'?"}

- id: spec_timing_same_channel
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A channel against itself
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - dataset: flt
        input: d
        output: d
  expect: {key: "timing_checks[0].output", line: 12, message: "the same channel 'd'"}

- id: spec_timing_on_a_model_dataset
  spec: |
    fqcheck: 1
    title: An analytic model has no channels to skew
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
    timing_checks:
      - {dataset: m, input: u, output: y}
  expect: {key: "timing_checks[0].dataset", line: 6, message: "is an analytic model"}

- id: spec_timing_misspelt_relation
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A relation that is not one
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - dataset: flt
        input: F
        output: d
        relation: derivitive
  expect: {key: "timing_checks[0].relation", line: 13, message: "derivative",
           hint: "did you mean 'derivative'?"}

- id: spec_timing_misspelt_tolerance
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: tolerance for tolerance_s
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - {dataset: flt, input: F, output: d, tolerance: 0.01}
  expect: {key: "timing_checks[0].tolerance", line: 10, message: "unknown key 'tolerance'",
           hint: "did you mean 'tolerance_s'?"}

- id: spec_timing_band_reversed
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A band from high to low
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - dataset: flt
        input: F
        output: d
        band: [10, 0.5]
  expect: {key: "timing_checks[0].band", line: 13, message: "needs lo < hi"}

- id: spec_timing_band_outside_the_data
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A band above what 50 Hz and settings.omega support
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - dataset: flt
        input: F
        output: d
        band: [60, 80]
  expect: {key: "timing_checks[0].band", line: 13, message: "lies outside what the data support"}

- id: spec_timing_duplicate_id
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Two timing checks of one id
    datasets:
      flt:
        file: ../data/good.csv
        channels:
          F: {column: force}
          d: {column: pos}
    timing_checks:
      - {dataset: flt, input: F, output: d}
      - {dataset: flt, input: F, output: d, band: [1, 10]}
  expect: {key: "timing_checks[1].id", line: 11, message: "timing check id 'timing:flt:F:d' is used twice"}

# === issue 20: the second round of hardening ==================================================
# --- --out: a rule that cannot destroy (fqcheck replaces only an empty directory or its own
# report); each spec below is valid, so the output rule is the only error ------------------

- id: out_dot_in_the_campaign_folder
  # `fqcheck run specs/case.yaml --out .` from the campaign folder once deleted the data,
  # the specs and the notes in it
  files: {notes.txt: {text: "flight cards, do not lose\n"}, data/good.csv: {csv: {}}}
  cwd: campaign
  args: [run, "{spec}", --out, "."]
  spec: &valid_model |
    fqcheck: 1
    title: A valid model campaign
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
  expect: {key: "--out", file: ".", message: "which fqcheck did not write",
           hint: "new or empty directory"}

- id: out_specs_directory
  args: [run, "{spec}", --out, "{campaign}/specs"]
  spec: *valid_model
  expect: {key: "--out", file: "specs", message: "holds 'case.yaml', which fqcheck did not write"}

- id: out_data_directory
  files: {data/good.csv: {csv: {}}}
  args: [run, "{spec}", --out, "{campaign}/data/"]
  spec: *valid_model
  expect: {key: "--out", file: "data", message: "holds 'good.csv', which fqcheck did not write"}

- id: out_campaign_root
  args: [run, "{spec}", --out, "{campaign}"]
  spec: *valid_model
  expect: {key: "--out", file: "campaign", message: "'data', 'out', 'specs'"}

- id: out_filesystem_root
  # was an internal error that left a temporary directory in /
  args: [run, "{spec}", --out, "/"]
  spec: *valid_model
  expect: {key: "--out", file: "/", message: "is the root of the file system"}

- id: out_report_with_a_foreign_file
  # an earlier report, and a file someone put beside it: replacing would delete the file
  files: {out/notes.txt: {text: "my notes on the report\n"}}
  run_only: true  # validate writes no report
  spec: *valid_model
  expect: {key: "--out", file: "out", message: "holds 'notes.txt', which fqcheck did not write"}

- id: out_name_too_long
  args: [run, "{spec}", --out, "{campaign}/<<X>>"]
  expand: {X: [x, 300]}
  spec: *valid_model
  expect: {key: "--out", file: "xxxxxxxx", message: "File name too long"}

- id: out_empty_string
  args: [run, "{spec}", --out, ""]
  spec: *valid_model
  expect: {key: null, file: "--out", message: "is empty"}

- id: out_usage_error_is_one_line
  args: [run]
  spec: *valid_model
  expect: {key: null, file: "fqcheck run", message: "the following arguments are required: SPEC",
           hint: "--help"}

# --- YAML that recursed -------------------------------------------------------------------

- id: yaml_recursive_alias
  spec: |
    fqcheck: 1
    title: An anchor used inside itself
    datasets:
      m: &m {model: {num: [1], den: [1, 1]}, condition: {again: *m}}
  expect: {key: datasets.m.condition.again, line: 4, message: "recursive alias"}

- id: yaml_recursive_merge
  spec: |
    fqcheck: 1
    title: A mapping merged into itself
    datasets:
      m: &m {model: {num: [1], den: [1, 1]}, <<: *m}
  expect: {key: datasets.m, line: 4, message: "recursive merge"}

- id: yaml_nesting_thousands_deep
  spec: "fqcheck: 1\ntitle: deep\nx: <<O>><<C>>\n"
  expand: {O: ["[", 5000], C: ["]", 5000]}
  expect: {key: null, line: 3, message: "nests deeper than 64 levels"}

- id: yaml_nesting_deep_block_mappings
  spec: "fqcheck: 1\ntitle: deep\nx:\n<<N>>"
  expand: {N: ["  - ", 200]}
  expect: {key: null, message: "nests deeper than 64 levels"}

- id: yaml_nesting_deep_through_aliases
  # each anchor nests the one before 30 levels deeper: small text, deep document
  spec: |
    fqcheck: 1
    title: deep by aliases
    a0: &a0 [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
    a1: &a1 [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[*a0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
    a2: &a2 [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[*a1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
  expect: {line: 3, message: "nests deeper than 64 levels (through aliases"}

- id: yaml_merge_chain_too_deep
  spec: "fqcheck: 1\ntitle: merges\nk0: &k0 {v: 1}\n<<M>>"
  expand: {M: ["k{i}: &k{i} {<<: *k{p}}\n", 100]}
  # a chain of 100 merges, each of the one before
  expect: {message: "nests deeper than"}

# --- names longer than the file system allows ----------------------------------------------

- id: spec_file_name_too_long
  args: [run, "{campaign}/specs/<<Y>>.yaml", --out, "{out}"]
  expand: {Y: [y, 300]}
  spec: *valid_model
  expect: {key: null, file: "yyyyyyyy", message: "File name too long"}

- id: data_file_name_too_long
  spec: |
    fqcheck: 1
    title: A data file name of 300 characters
    datasets:
      flt:
        file: ../data/<<Z>>.csv
        channels: {F: {column: force}}
  expand: {Z: [z, 300]}
  expect: {key: datasets.flt.file, line: 5, message: "File name too long"}

# --- the environment ----------------------------------------------------------------------

- id: env_source_date_epoch_word
  env: {SOURCE_DATE_EPOCH: "yesterday"}
  spec: *valid_model
  expect: {key: null, file: "SOURCE_DATE_EPOCH", message: "'yesterday' is not a Unix time"}

- id: env_source_date_epoch_overflow
  env: {SOURCE_DATE_EPOCH: "99999999999999999999"}
  spec: *valid_model
  expect: {key: null, file: "SOURCE_DATE_EPOCH", message: "is not a Unix time"}

- id: env_source_date_epoch_fraction
  env: {SOURCE_DATE_EPOCH: "1700000000.5"}
  spec: *valid_model
  expect: {key: null, file: "SOURCE_DATE_EPOCH", message: "is not a Unix time"}

- id: env_source_date_epoch_negative
  env: {SOURCE_DATE_EPOCH: "-99999999999"}
  spec: *valid_model
  expect: {key: null, file: "SOURCE_DATE_EPOCH", message: "is not a Unix time"}

- id: env_fqcheck_jobs_word
  env: {FQCHECK_JOBS: "many"}
  spec: *valid_model
  expect: {key: null, file: "FQCHECK_JOBS", message: "'many' is not a whole number"}

# --- data files that broke the readers ----------------------------------------------------

- id: data_csv_field_over_128_kib
  files: {data/good.csv: {csv: {long_field: {column: pos, t: 5.0, chars: 200000}}}}
  spec: &flt_csv |
    fqcheck: 1
    title: Flight record
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    responses:
      r: {dataset: flt, input: F, output: d}
  expect: {key: datasets.flt.file, line: 5, message: "field larger than field limit"}

- id: data_hdf5_enormous_declared_shape
  files: {data/flight.h5: {h5: {kind: huge_shape}}}
  spec: &flt_h5 |
    fqcheck: 1
    title: Flight record in HDF5
    datasets:
      flt:
        file: ../data/flight.h5
        channels: {F: {column: force}, d: {column: pos}}
    responses:
      r: {dataset: flt, input: F, output: d}
  expect: {key: datasets.flt.channels.d.column, line: 6,
           message: "declares 1099511627776 values; fqcheck reads at most 20,000,000"}

- id: data_hdf5_enormous_matrix_column
  files: {data/flight.h5: {h5: {kind: huge_matrix}}}
  spec: |
    fqcheck: 1
    title: A column of a matrix that declares 2^31 rows
    datasets:
      flt:
        file: ../data/flight.h5
        channels: {F: {column: force}, d: {column: "pos[:, 1]"}}
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "declares 2147483648 values"}

- id: data_hdf5_corrupt_chunk
  files: {data/flight.h5: {h5: {kind: corrupt_chunk}}}
  spec: *flt_h5
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "cannot read dataset 'pos'"}

- id: data_mat73_corrupt_chunk
  files: {data/flight.mat: {h5: {kind: corrupt_chunk, mat73: true}}}
  spec: &flt_mat |
    fqcheck: 1
    title: Flight record in MATLAB v7.3
    datasets:
      flt:
        file: ../data/flight.mat
        channels: {F: {column: force}, d: {column: pos}}
    responses:
      r: {dataset: flt, input: F, output: d}
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "cannot read dataset 'pos'"}

# --- reading what it should not: links resolved, other files refused -----------------------

- id: data_symlink_to_a_file_outside
  files: {../elsewhere/flight.csv: {csv: {}},
          data/good.csv: {symlink: "{campaign}/../elsewhere/flight.csv"}}
  spec: *flt_csv
  expect: {key: datasets.flt.file, line: 5, message: "(a link to ", hint: "allow_outside_paths"}

- id: data_symlink_to_a_directory_outside
  files: {../elsewhere/flight.csv: {csv: {}}, data/flights: {symlink: "../../elsewhere"}}
  spec: |
    fqcheck: 1
    title: A directory link out of the campaign
    datasets:
      flt:
        file: ../data/flights/flight.csv
        channels: {F: {column: force}, d: {column: pos}}
  expect: {key: datasets.flt.file, line: 5, message: "outside the campaign directory"}

- id: data_symlink_to_a_system_file
  files: {data/good.csv: {symlink: "/etc/passwd"}}
  spec: *flt_csv
  expect: {key: datasets.flt.file, line: 5, message: "(a link to /etc/passwd)"}

- id: data_hdf5_external_link
  files: {../elsewhere/other.h5: {h5: {kind: good}},
          data/flight.h5: {h5: {kind: external_link, target: "{campaign}/../elsewhere/other.h5"}}}
  spec: *flt_h5
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "is an external link to",
           hint: "allow_outside_paths: true"}

- id: data_hdf5_external_storage_in_a_system_file
  # the dataset's bytes would come from /etc/passwd (once they did, into the report)
  files: {data/flight.h5: {h5: {kind: external_storage, target: /etc/passwd}}}
  spec: *flt_h5
  expect: {key: datasets.flt.channels.d.column, line: 6,
           message: "keeps its data in the external file(s) '/etc/passwd'"}

- id: data_hdf5_external_storage_beside_it
  # refused even inside the campaign: the spec names one file, the bytes are in another
  files: {data/pos.bin: {raw_floats: pos},
          data/flight.h5: {h5: {kind: external_storage, target: "{campaign}/data/pos.bin"}}}
  spec: *flt_h5
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "external file(s)"}

- id: data_hdf5_virtual_dataset
  files: {../elsewhere/src.h5: {h5: {kind: good}},
          data/flight.h5: {h5: {kind: virtual, target: "{campaign}/../elsewhere/src.h5"}}}
  spec: *flt_h5
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "is a virtual dataset"}

- id: data_mat73_external_link
  files: {../elsewhere/other.h5: {h5: {kind: good}},
          data/flight.mat: {h5: {kind: external_link, mat73: true,
                                 target: "{campaign}/../elsewhere/other.h5"}}}
  spec: *flt_mat
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "is an external link to"}

- id: data_mat73_virtual_dataset
  files: {../elsewhere/src.h5: {h5: {kind: good}},
          data/flight.mat: {h5: {kind: virtual, mat73: true,
                                 target: "{campaign}/../elsewhere/src.h5"}}}
  spec: *flt_mat
  expect: {key: datasets.flt.channels.d.column, line: 6, message: "is a virtual dataset"}

# --- numbers: finite, bounded, inside the parameter's domain ---------------------------------

- id: number_fixed_omega_1e300
  spec: |
    fqcheck: 1
    title: Fixed omega 1e300
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {omega: 1e300}}
  expect: {key: fits.f.fixed.omega, line: 8, message: "larger in magnitude than 1e+15"}

- id: number_fixed_omega_1e200
  spec: |
    fqcheck: 1
    title: Fixed omega 1e200
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {omega: 1e200}}
  expect: {key: fits.f.fixed.omega, line: 8, message: "larger in magnitude"}

- id: number_fixed_gain_1e300
  spec: |
    fqcheck: 1
    title: Fixed gain 1e300
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {K: 1.0e+300}}
  expect: {key: fits.f.fixed.K, line: 8, message: "larger in magnitude than 1e+15"}

- id: number_fixed_negative_tau_in_a_dropback_check
  # once tried to allocate 3 PiB for the step-and-release
  spec: |
    fqcheck: 1
    title: Negative fixed delay
    datasets:
      m: {model: {num: [2.0, 1.6], den: [1, 2.8, 4.0], delay: 0.1}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: pitch_rate_sp, range: [0.3, 30], fixed: {tau: -0.5}}
    checks:
      - {criterion: dropback, fit: f}
  expect: {key: fits.f.fixed.tau, line: 8, message: "fixed delay -0.5 s of 'tau' is below its lower bound 0 s",
           hint: "a delay is not negative"}

- id: number_fixed_nan
  spec: |
    fqcheck: 1
    title: Fixed NaN
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], fixed: {zeta: .nan}}
  expect: {key: fits.f.fixed.zeta, line: 8, message: "must be a finite number"}

- id: number_initial_inf
  spec: |
    fqcheck: 1
    title: Initial infinity
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], initial: {omega: .inf}}
  expect: {key: fits.f.initial.omega, line: 8, message: "must be a finite number"}

- id: number_bounds_infinite
  spec: |
    fqcheck: 1
    title: Bounds to infinity
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], bounds: {omega: [1, .inf]}}
  expect: {key: "fits.f.bounds.omega[1]", line: 8, message: "must be a finite number"}

- id: number_condition_nan
  spec: |
    fqcheck: 1
    title: NaN airspeed
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16]}, condition: {V_tas_mps: .nan}}
  expect: {key: datasets.m.condition.V_tas_mps, line: 4, message: "must be a finite number"}

- id: number_omega_grid_extreme
  # float infinity to integer: 5e-324 to 1.7e308 rad/s
  spec: |
    fqcheck: 1
    title: Extreme grid
    settings:
      omega: {min: 5.0e-324, max: 1.7e+308}
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
    responses:
      r: {dataset: m}
  expect: {key: settings.omega.min, line: 4, message: "greater than or equal to 0.000001"}

- id: number_omega_grid_too_many_points
  spec: |
    fqcheck: 1
    title: A million-point grid
    settings:
      omega: {min: 1.0e-6, max: 1.0e+6, points_per_decade: 1000}
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: settings.omega, line: 4, message: "make 12001 points; at most 5000"}

- id: number_response_grid_too_many_points
  spec: |
    fqcheck: 1
    title: A response's grid override
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
    responses:
      r: {dataset: m, omega: {min: 1.0e-5, points_per_decade: 1000}}
  expect: {key: responses.r.omega, line: 6, message: "at most 5000"}

- id: number_fit_range_beyond_any_frequency
  spec: |
    fqcheck: 1
    title: Fit range to 1e300
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: first_over_first, range: [0.3, 1.0e+300]}
  expect: {key: "fits.f.range[1]", line: 8, message: "larger in magnitude"}

- id: number_model_coefficient_1e300
  spec: |
    fqcheck: 1
    title: Coefficient 1e300
    datasets:
      m: {model: {num: [1], den: [1, 1.0e+300, 1.0e+300]}}
  expect: {key: "datasets.m.model.den[1]", line: 4, message: "larger in magnitude than 1e+100"}

- id: number_tolerance_nan_is_not_a_pass
  # muad_sigma .nan turned a fail (464 % of the envelope) into PASS, recorded nowhere;
  # muad_sigma is no tolerance now (settings.confidence is), the class is any NaN tolerance
  spec: &two_models |
    fqcheck: 1
    title: Two clearly different models
    datasets:
      a: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
      b: {model: {num: [100], den: [1, 4, 100], delay: 0.12}}
    responses:
      a: {dataset: a}
      b: {dataset: b}
    fits:
      a: {response: a, form: second_order, range: [0.3, 30]}
      b: {response: b, form: second_order, range: [0.3, 30]}
    comparisons:
      - kind: redesign_transparency
        baseline: a
        candidate: b
        tolerances: {param_rel: .nan}
  expect: {key: "comparisons[0].tolerances.param_rel", line: 16, message: "must be a finite number, got nan"}

- id: number_tolerance_inf
  spec: |
    fqcheck: 1
    title: Infinite tolerance
    datasets:
      a: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
      b: {model: {num: [100], den: [1, 4, 100], delay: 0.12}}
    responses:
      a: {dataset: a}
      b: {dataset: b}
    fits:
      a: {response: a, form: second_order, range: [0.3, 30]}
      b: {response: b, form: second_order, range: [0.3, 30]}
    comparisons:
      - {kind: redesign_transparency, baseline: a, candidate: b, tolerances: {spread_fraction: .inf}}
  expect: {key: "comparisons[0].tolerances.spread_fraction", line: 13, message: "must be a finite number, got inf"}

- id: number_tolerance_nan_per_parameter
  spec: |
    fqcheck: 1
    title: NaN parameter tolerance
    datasets:
      a: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
      b: {model: {num: [100], den: [1, 4, 100], delay: 0.12}}
    responses:
      a: {dataset: a}
      b: {dataset: b}
    fits:
      a: {response: a, form: second_order, range: [0.3, 30]}
      b: {response: b, form: second_order, range: [0.3, 30]}
    comparisons:
      - kind: model_validation
        baseline: a
        candidate: b
        tolerances: {param_rel: {omega: .nan, zeta: 0.1}}
  expect: {key: "comparisons[0].tolerances.param_rel.omega", line: 16, message: "must be a finite number"}

- id: number_tolerance_band_of_strings
  spec: |
    fqcheck: 1
    title: A band as text
    datasets:
      a: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
      b: {model: {num: [100], den: [1, 4, 100], delay: 0.12}}
    responses:
      a: {dataset: a}
      b: {dataset: b}
    fits:
      a: {response: a, form: second_order, range: [0.3, 30]}
      b: {response: b, form: second_order, range: [0.3, 30]}
    comparisons:
      - {kind: redesign_transparency, baseline: a, candidate: b, tolerances: {band: ["0.1", "10"]}}
  expect: {key: "comparisons[0].tolerances.band[0]", line: 13, message: "must be a valid number, got '0.1'"}

- id: number_criterion_option_inf
  spec: |
    fqcheck: 1
    title: Infinite pilot delay
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: neal_smith, response: r, options: {pilot_delay_s: .inf}}
  expect: {key: "checks[0].options.pilot_delay_s", line: 10, message: "must be a finite number"}

- id: number_inline_boundary_nan
  spec: |
    fqcheck: 1
    title: NaN in an inline boundary
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - criterion: equivalent_time_delay
        fit: f
        boundaries: {equivalent_delay.level1: {max: .nan}}
  expect: {key: "checks[0].boundaries.equivalent_delay.level1", line: 12, message: "max: must be a finite number"}

- id: number_simulation_seed_negative
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Negative seed
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
      sim:
        simulate: {model: {num: [1], den: [1, 1]}, input: {dataset: flt, channel: F},
                   output: y, noise_std: 0.1, seed: -1}
  expect: {key: datasets.sim.simulate.seed, line: 9, message: "greater than or equal to 0"}

# --- limits on every size the spec controls (docs/reliability.md) ---------------------------

- id: limit_title_two_megabytes
  # a 2 MB title ran past several minutes
  spec: "fqcheck: 1\ntitle: <<T>>\ndatasets:\n  m: {model: {num: [1], den: [1, 1]}}\n"
  expand: {T: [x, 2000000]}
  expect: {key: title, line: 2, message: "a string of 2000000 characters; at most 500"}

- id: limit_purpose_too_long
  spec: "fqcheck: 1\ntitle: t\npurpose: <<T>>\ndatasets:\n  m: {model: {num: [1], den: [1, 1]}}\n"
  expand: {T: [y, 20001]}
  expect: {key: purpose, line: 3, message: "at most 20000"}

- id: limit_id_too_long
  spec: "fqcheck: 1\ntitle: t\ndatasets:\n  m<<I>>: {model: {num: [1], den: [1, 1]}}\n"
  expand: {I: [i, 64]}
  expect: {key: datasets, line: 4, message: "invalid id"}

- id: limit_thousands_of_windows
  # a response asking for thousands of windows ran past several minutes
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Two thousand windows
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    responses:
      r: {dataset: flt, input: F, output: d, windows: [<<W>>2.0]}
  expand: {W: ["2.0, ", 2000]}
  expect: {key: responses.r.windows, line: 8, message: "2001 items; at most 12"}

- id: limit_cost_points
  spec: |
    fqcheck: 1
    title: A hundred million cost points
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30], cost: {n_points: 100000000}}
  expect: {key: fits.f.cost.n_points, line: 8, message: "less than or equal to 1000"}

- id: limit_model_order
  spec: "fqcheck: 1\ntitle: t\ndatasets:\n  m: {model: {num: [1], den: [<<C>>1]}}\n"
  expand: {C: ["1, ", 40]}
  expect: {key: datasets.m.model.den, line: 4, message: "41 items; at most 31"}

- id: limit_state_space_size
  spec: "fqcheck: 1\ntitle: t\ndatasets:\n  m: {model: {A: [<<R>>[0]], B: [[1]], C: [[1]], D: [[0]]}}\n"
  expand: {R: ["[0], ", 40]}
  expect: {key: datasets.m.model.A, line: 4, message: "41 items; at most 30"}

- id: limit_segments
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Two hundred segments
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}}
        segments: [<<S>>[59.9, 60]]
  expand: {S: ["[{p}.1, {p}.2], ", 150]}
  expect: {key: datasets.flt.segments, line: 7, message: "151 items; at most 100"}

- id: limit_custom_form_integrators
  spec: |
    fqcheck: 1
    title: A million integrators
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, range: [0.3, 30], form: {denominator: {s: 1000000}}}
  expect: {key: fits.f.form.denominator.s, line: 8, message: "less than or equal to 10"}

- id: limit_option_list
  spec: |
    fqcheck: 1
    title: A huge option
    datasets:
      m: {model: {num: [41.616], den: [1, 16.728, 416.16], delay: 0.01}}
    responses:
      r: {dataset: m}
    fits:
      f: {response: r, form: second_order, range: [0.3, 30]}
    checks:
      - {criterion: muad, fit: f, options: {muad_band: [<<L>>1]}}
  expand: {L: ["1, ", 1500]}
  expect: {key: "checks[0].options.muad_band", line: 10, message: "1501 items (at most 1000)"}

- id: limit_control_character_in_title
  # "\e[31m" and "\a" in a quoted string: refused, and shown escaped, never raw
  spec: |
    fqcheck: 1
    title: "Campaign \e[31mRED\a"
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: title, line: 2, message: "control character U+001B"}

- id: limit_control_character_in_a_column_is_echoed_escaped
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Escape in a column name
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: "force\e]0;owned\a"}}
  expect: {key: datasets.flt.channels.F.column, line: 6, message: "control character U+001B"}

- id: limit_bidi_override_echoed_escaped
  # U+202E would reverse the rest of the terminal line; it is shown as \u202e
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Right-to-left override in a column
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: "force\u202Eevil"}}
  expect: {key: datasets.flt.channels.F.column, line: 6, message: "no column 'force\\u202eevil'"}

# --- messages that name their key ------------------------------------------------------------

- id: message_window_longer_than_the_record
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A 100 s window on a 60 s record
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    responses:
      r: {dataset: flt, input: F, output: d, windows: [10, 100]}
  expect: {key: "responses.r.windows[1]", line: 8, message: "window 100 s is longer than the record"}

- id: message_window_longer_than_every_segment
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A window longer than each segment
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
        segments: [[0, 25], [30, 55]]
    responses:
      r: {dataset: flt, input: F, output: d, windows: [30]}
  expect: {key: "responses.r.windows[0]", line: 9, message: "longer than the longest segment"}

- id: message_window_too_short
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A 10 ms window at 50 Hz
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    responses:
      r: {dataset: flt, input: F, output: d, windows: [0.01]}
  expect: {key: "responses.r.windows[0]", line: 8, message: "holds 0 sample(s) at 50 Hz"}

- id: message_timing_window_too_short
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: A timing check's window too short
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    timing_checks:
      - {dataset: flt, input: F, output: d, windows: [0.01]}
  expect: {key: "timing_checks[0].windows[0]", line: 8, message: "holds 0 sample(s) at 50 Hz"}

- id: message_pull_and_release_beyond_the_record
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: Release after the record ends
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    phugoid:
      p: {dataset: flt, channel: d, release: 100}
  expect: {key: phugoid.p.release, line: 8, message: "release 100 s is outside the record"}

- id: message_pull_and_release_end_beyond_the_record
  files: {data/good.csv: {csv: {}}}
  spec: |
    fqcheck: 1
    title: The phugoid's end after the record ends
    datasets:
      flt:
        file: ../data/good.csv
        channels: {F: {column: force}, d: {column: pos}}
    phugoid:
      p: {dataset: flt, channel: d, release: 10, end: 100}
  expect: {key: phugoid.p.end, line: 8, message: "end 100 s is beyond the record"}

- id: spec_is_a_named_pipe
  # reading it would block for ever
  files: {specs/pipe.yaml: {fifo: true}}
  args: [run, "{campaign}/specs/pipe.yaml", --out, "{out}"]
  spec: *valid_model
  expect: {key: null, file: "pipe.yaml", message: "is not a regular file"}

- id: data_file_is_a_named_pipe
  files: {data/good.csv: {fifo: true}}
  spec: *flt_csv
  expect: {key: datasets.flt.file, line: 5, message: "is not a regular file"}

- id: out_through_a_loop_of_links
  # was an internal error (RuntimeError: Symlink loop)
  files: {loop_a: {symlink: loop_b}, loop_b: {symlink: loop_a}}
  args: [run, "{spec}", --out, "{campaign}/loop_a/out"]
  spec: *valid_model
  expect: {key: "--out", file: "loop_a", message: "a loop of symbolic links"}

- id: limit_noncharacter_in_title
  # XML (the report) refuses U+FFFF; it once ran to a report with a font warning
  spec: |
    fqcheck: 1
    title: "A title with \uFFFF in it"
    datasets:
      m: {model: {num: [1], den: [1, 1]}}
  expect: {key: title, line: 2, message: "non-character U+FFFF at position 13"}
