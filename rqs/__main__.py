from rqs.shell import main

raise SystemExit(main())
