# A study on Kubernetes: an Indexed Job with one pod per shard (completionMode: Indexed).
# Kubernetes gives pod i the env JOB_COMPLETION_INDEX=i; `--shard auto --shard-count 4` turns it
# into shard i/4, i.e. the cases k of the plan with k mod 4 = i. Keep --shard-count equal to
# `completions`. Every pod writes its own cases' files, atomically, into one shared folder (a
# ReadWriteMany volume), so pods never write the same file.
#
#   kubectl apply -f scripts/k8s/indexed-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/glider-study
#   kubectl apply -f scripts/k8s/merge-job.yaml      # fmu-runner merge: checks + summary.csv
#
# A failed pod is retried for its own index only (backoffLimitPerIndex, Kubernetes >= 1.29);
# rerunning a shard fills its gaps, finished cases are kept.
# Replace the image with one holding fmu-runner, the FMU and the scenario (see docs/scale-out.md),
# and the claim with a ReadWriteMany volume that the merge job mounts too.
apiVersion: batch/v1
kind: Job
metadata:
  name: glider-study
  labels:
    app.kubernetes.io/name: glider-study
spec:
  completionMode: Indexed
  completions: 4          # N shards ...
  parallelism: 4          # ... all at once (fewer is fine: the rest wait)
  backoffLimitPerIndex: 2
  maxFailedIndexes: 0     # a shard that still fails after its retries fails the Job
  template:
    metadata:
      labels:
        app.kubernetes.io/name: glider-study
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: fmu-runner:0.1.0     # your image: fmu-runner + FMU + scenario
          command:
            - fmu-runner
            - run
            - /study/scenario.yaml
            - --out
            - /results/study
            - --shard
            - auto
            - --shard-count
            - "4"         # = completions
            - --threads
            - $(RUNNER_THREADS)
          env:
            # One runner worker thread per CPU of the pod's limit (rounded up to a whole core);
            # Kubernetes expands $(RUNNER_THREADS) in the command above.
            - name: RUNNER_THREADS
              valueFrom:
                resourceFieldRef:
                  resource: limits.cpu
                  divisor: "1"
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: glider-results   # ReadWriteMany
