# Example (not tested here): a sharded `agpush generate` as a Kubernetes
# Indexed Job. Each pod gets JOB_COMPLETION_INDEX; with AGPUSH_NUM_SHARDS it
# picks its shard (agpush generate prints which). `completions` must equal
# AGPUSH_NUM_SHARDS. Pods that fail are retried and resume their shard.
# Afterwards run `agpush merge /data/run/dataset /data/run/shard-*` once
# (for instance as a second Job), then `agpush inspect /data/run/dataset`.
apiVersion: batch/v1
kind: Job
metadata:
  name: agpush-generate
spec:
  completionMode: Indexed
  completions: 100
  parallelism: 20
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: generate
          image: registry.example.org/agpush:latest   # a Debian 12 image with agpush built (tools/build.sh)
          command: ["/bin/sh", "-c"]
          args:
            - exec agpush generate /agpush/scenarios/random.yaml --count 1000000 --jobs 2
                --layout "$LAYOUT" --features "$FEATURES" --out /data/run/shard-$(printf %05d "$JOB_COMPLETION_INDEX")
          env:
            - name: AGPUSH_NUM_SHARDS
              value: "100"
            - name: LAYOUT            # tar: packs of 1000 samples, shards by packs (files: one file per sample file)
              value: "tar"
            - name: FEATURES          # descriptor matrices stored per pack as samples are made
              value: "agosf-3,agvfh"
            - name: LP_NUM_THREADS
              value: "0"
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: agpush-data}   # ReadWriteMany: every shard writes its own folder
